#!/usr/bin/env bash
# The audit of early verdicts: Table I, the atlas's paper cell and the atlas with every trial run
# to its end (sweep.early_stop=false) and the search that made reports/ (sweep.guess=none), then
# camctl audit over the three. Resumable: rerun the same command after an interruption.
# Usage: audit.sh [FOLDER] [JOBS]
set -euo pipefail
out="${1:-reports/audit}"
jobs="${2:-2}"
full=(sweep.early_stop=false sweep.guess=none)
start=$(date +%s)
camctl sweep "${full[@]}" --out "$out/table1" --jobs "$jobs"
camctl sweep "${full[@]}" --out "$out/paper_cell" --jobs "$jobs" \
  --axis controller=zmp_only,qp_cam,hqp_cam --axis push.step=3 \
  --axis push.phase=0.97273 --axis push.azimuth_deg=180
camctl sweep sweep=atlas "${full[@]}" --out "$out/atlas" --jobs "$jobs"
camctl audit "$out/table1" "$out/paper_cell" "$out/atlas" --out "$out"
echo "audit: $(( $(date +%s) - start )) s -> $out/audit.md"
