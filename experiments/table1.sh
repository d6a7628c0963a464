#!/usr/bin/env bash
# The paper's Table I: max withstood -x push (0.1 s from 7.5 s) per controller and foot size,
# to 1 N. Resumable: rerun the same command after an interruption.
set -euo pipefail
camctl sweep --out "${1:-reports/paper/table1}" --jobs 2
