#!/usr/bin/env bash
# The paper's walking experiment (Section V-C, Figs. 8-9) in simulation: a 10.2 kg pendulum
# released 0.33 m above the waist strikes it front to back in the 4th single support, with the
# paper's gait timing (SSP 0.65 / DSP 0.45 s); the three controllers. Snapshots at the
# impact and after it for the Fig. 8 strip. About 3 min on a 2-core machine.
set -euo pipefail
out=${1:-reports/paper/fig9}
rm -rf "$out"
common=(walking=paper_timing push=pendulum_paper "sim.snapshot_times_s=[7.8,8.0,8.2,8.4,8.6,8.8,9.2]")
camctl run controller=hqp_cam "${common[@]}" --out "$out/hqp_cam" -q &
camctl run controller=qp_cam "${common[@]}" --out "$out/qp_cam" -q
wait
camctl run controller=zmp_only "${common[@]}" --out "$out/zmp_only" -q
camctl report "$out" --out "$out/report"
