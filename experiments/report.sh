#!/usr/bin/env bash
# Every figure and table of reports/paper from the study folders above.
set -euo pipefail
camctl report reports/paper/fig6 reports/paper/fig7 reports/paper/weight_ratio reports/paper/table1 \
  --out reports/paper
