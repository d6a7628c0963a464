#!/usr/bin/env bash
# Beyond the paper: the push atlas (camctl/conf/sweep/atlas.yaml: 8 directions x 4 onsets of
# step 3, foot 1.0, to 2 N) for the two stepping controllers, zmp_step and hqp_cam_step, into
# reports/atlas_stepping; then its report, drawn beside reports/atlas. The search's upper bound
# is 1200 N: stepping outlasts 600 N in Table I's cell. Resumable. Usage: atlas_stepping.sh [FOLDER] [JOBS]
set -euo pipefail
out="${1:-reports/atlas_stepping}"
jobs="${2:-2}"
start=$(date +%s)
camctl sweep sweep=atlas sweep.hi=1200 --out "$out" --jobs "$jobs" \
  --axis controller=zmp_step,hqp_cam_step --axis push.step=3 \
  --axis push.phase=0.1,0.29,0.5,0.97273 --axis push.azimuth_deg=0,45,90,135,180,225,270,315
camctl report reports/atlas "$out" --out "$out"
echo "atlas_stepping: $(( $(date +%s) - start )) s -> $out/report.md"
