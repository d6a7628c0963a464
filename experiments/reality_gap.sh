#!/usr/bin/env bash
# The reality gap's baseline question: zmp_only's CP excursion at the paper's 317 and 350 N
# pushes, and zmp_only's and hqp_cam's thresholds (Table I's search, foot 1.0, 1 N), against each
# candidate for camctl's stronger ankle-only baseline: a sensor-to-actuator latency, a real
# robot's sensing (sensing=typical, seed 0), the paper's 100 kg (a 5.79 kg payload on the upper
# body). Resumable: rerun the same command. Usage: reality_gap.sh [FOLDER] [JOBS]
set -euo pipefail
out="${1:-reports/reality_gap}"
jobs="${2:-2}"
start=$(date +%s)
candidates=(
  "nominal:"
  "delay_2:sensing.delay_ticks=2"
  "delay_4:sensing.delay_ticks=4"
  "delay_8:sensing.delay_ticks=8"
  "delay_16:sensing.delay_ticks=16"
  "mass_100kg:robot.mismatch.payload_kg=5.79"
  "typical:sensing=typical"
)
for c in "${candidates[@]}"; do
  name=${c%%:*}
  override=${c#*:}
  for force in 317 350; do
    run="$out/runs/${name}_${force}n"
    [ -d "$run" ] || camctl run controller=zmp_only push.force_n="$force" $override \
      sim.duration_s=10 --out "$run" -q
  done
done
camctl sweep --out "$out/sweeps/delay" --jobs "$jobs" -q \
  --axis controller=zmp_only,hqp_cam --axis sensing.delay_ticks=0,2,4,8,16
camctl sweep robot.mismatch.payload_kg=5.79 --out "$out/sweeps/mass_100kg" --jobs "$jobs" -q \
  --axis controller=zmp_only,hqp_cam
camctl sweep sensing=typical --out "$out/sweeps/typical" --jobs "$jobs" -q \
  --axis controller=zmp_only,hqp_cam
echo "reality_gap: $(( $(date +%s) - start )) s -> $out"
