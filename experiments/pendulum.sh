#!/usr/bin/env bash
# How hard a pendulum each controller withstands: the drop height of the paper's 10.2 kg bob
# searched to 1 cm at the paper's onset (4th single support, the paper's gait timing).
# Resumable: rerun the same command after an interruption.
set -euo pipefail
camctl sweep sweep=pendulum push=pendulum_paper walking=paper_timing \
  --out "${1:-reports/pendulum}" --jobs 2
