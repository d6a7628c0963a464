#!/usr/bin/env bash
# Beyond the paper (its future work): Table I's search for the ankle (zmp_only), the ankle and
# the CAM (hqp_cam) and each with stepping (zmp_step, hqp_cam_step), at the three foot sizes,
# to 1 N, up to 1200 N (stepping outlasts the default 600 N), into reports/stepping; then its
# report. Resumable. Usage: stepping.sh [FOLDER] [JOBS]
set -euo pipefail
out="${1:-reports/stepping}"
jobs="${2:-2}"
start=$(date +%s)
camctl sweep sweep.hi=1200 --out "$out" --jobs "$jobs" \
  --axis controller=zmp_only,hqp_cam,zmp_step,hqp_cam_step --axis robot.foot_scale=1.0,0.85,0.7
camctl report "$out" --out "$out"
echo "stepping: $(( $(date +%s) - start )) s -> $out/report.md"
