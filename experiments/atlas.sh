#!/usr/bin/env bash
# The push-recovery atlas: max withstood 0.1 s pelvis push over 8 directions x 4 onsets of
# step 3, for zmp_only, qp_cam and hqp_cam, foot 1.0, to 2 N (camctl/conf/sweep/atlas.yaml); then the
# paper's cell (azimuth 180 at 7.5 s) to 1 N with Table I's search, and the report.
# Resumable: rerun the same command after an interruption. Usage: atlas.sh [FOLDER] [JOBS]
set -euo pipefail
out="${1:-reports/atlas}"
jobs="${2:-2}"
start=$(date +%s)
camctl sweep sweep=atlas --out "$out" --jobs "$jobs"
camctl sweep --out "$out/paper_cell" --jobs "$jobs" \
  --axis controller=zmp_only,qp_cam,hqp_cam --axis push.step=3 \
  --axis push.phase=0.97273 --axis push.azimuth_deg=180
camctl report "$out" --out "$out"
echo "atlas: $(( $(date +%s) - start )) s -> $out/report.md"
