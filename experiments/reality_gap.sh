#!/usr/bin/env bash
# The reality gap's baseline question: the CP excursion of zmp_only at the paper's 317 and 350 N
# pushes and of hqp_cam at 350 N (Figs. 7 and 6), and the thresholds of zmp_only and hqp_cam
# (Table I's search, foot 1.0, 1 N), against each candidate for camctl's stronger ankle-only
# baseline: a sensor-to-actuator latency, a real robot's sensing (sensing=typical, seed 0), the
# paper's 100 kg (a 5.79 kg payload on the upper body). Resumable: rerun the same command.
# Usage: reality_gap.sh [FOLDER] [JOBS]
set -euo pipefail
out="${1:-reports/reality_gap}"
jobs="${2:-2}"
start=$(date +%s)
candidates=(
  "nominal:"
  "delay_2:sensing.delay_ticks=2"
  "delay_4:sensing.delay_ticks=4"
  "delay_6:sensing.delay_ticks=6"
  "delay_8:sensing.delay_ticks=8"
  "delay_16:sensing.delay_ticks=16"
  "mass_100kg:robot.mismatch.payload_kg=5.79"
  "typical:sensing=typical"
)
for c in "${candidates[@]}"; do
  name=${c%%:*}
  override=${c#*:}
  for pair in zmp_only:317 zmp_only:350 hqp_cam:350; do  # Fig. 7's baseline; Fig. 6
    controller=${pair%%:*}
    force=${pair#*:}
    run="$out/runs/${name}_${controller}_${force}n"
    [ -d "$run" ] || camctl run controller="$controller" push.force_n="$force" $override \
      sim.duration_s=10 --out "$run" -q
  done
done
# Thresholds where the walk stands up to the latency: zmp_only to 4 ticks; hqp_cam to 2 (at 4
# ticks its trial at 344 N neither falls nor settles in 24 s, the run below; from 6 ticks the
# unpushed walk falls, the runs above).
camctl sweep controller=zmp_only --out "$out/sweeps/delay_zmp_only" --jobs "$jobs" -q \
  --axis sensing.delay_ticks=0,2,4
camctl sweep controller=hqp_cam --out "$out/sweeps/delay_hqp_cam" --jobs "$jobs" -q \
  --axis sensing.delay_ticks=0,2
[ -d "$out/runs/delay_4_hqp_cam_344n" ] || camctl run controller=hqp_cam push.force_n=344 \
  sensing.delay_ticks=4 --out "$out/runs/delay_4_hqp_cam_344n" -q || true
camctl sweep robot.mismatch.payload_kg=5.79 --out "$out/sweeps/mass_100kg" --jobs "$jobs" -q \
  --axis controller=zmp_only,hqp_cam
camctl sweep sensing=typical --out "$out/sweeps/typical" --jobs "$jobs" -q \
  --axis controller=zmp_only,hqp_cam
echo "reality_gap: $(( $(date +%s) - start )) s -> $out"
