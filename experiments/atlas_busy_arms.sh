#!/usr/bin/env bash
# Beyond the paper: the push atlas's grid (camctl/conf/sweep/atlas.yaml) for busy_arms, hqp_cam with
# both hands held still above CAM; then the report that draws it with reports/atlas (the same
# push grid). Resumable. Usage: atlas_busy_arms.sh [FOLDER] [JOBS]
set -euo pipefail
out="${1:-reports/atlas_busy_arms}"
jobs="${2:-2}"
start=$(date +%s)
camctl sweep sweep=atlas --out "$out" --jobs "$jobs" \
  --axis controller=busy_arms --axis push.step=3 --axis push.phase=0.1,0.29,0.5,0.97273 \
  --axis push.azimuth_deg=0,45,90,135,180,225,270,315
camctl report reports/atlas "$out" --out "$out"
echo "atlas_busy_arms: $(( $(date +%s) - start )) s -> $out/report.md"
