#!/usr/bin/env bash
# Every committed study of the paper, regenerated into one folder: Figs. 5-7 (runs and the
# snapshot strip, when an OpenGL back-end is there), the weight-ratio ablation, Table I, and
# report.md; prints the wall time. Usage: paper.sh [FOLDER] (default outputs/paper).
# The runs go first (Figs. 6 and 7 side by side), then Table I on both cores.
set -euo pipefail
out="${1:-outputs/paper}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
start=$(date +%s)
bash "$here/fig6.sh" "$out/fig6" &
bash "$here/fig7.sh" "$out/fig7"
wait
bash "$here/weight_ratio.sh" "$out/weight_ratio"
rm -rf "$out/table1"
bash "$here/table1.sh" "$out/table1"
camctl report "$out/fig6" "$out/fig7" "$out/weight_ratio" "$out/table1" --out "$out" > /dev/null
echo "paper: $(( $(date +%s) - start )) s -> $out/report.md"
