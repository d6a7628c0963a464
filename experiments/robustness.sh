#!/usr/bin/env bash
# The reality gap's study: the max force of zmp_only, qp_cam and hqp_cam (Table I's search, foot
# 1.0, 1 N) against one imperfection at a time, at the paper's push and at the atlas cell where
# CAM helps most (azimuth 135, mid single support of step 3): sensing noise at 1 and 2 times
# sensing=typical over five seeds (F50 and its interval, survival.csv), latency 1 ms, a payload
# of 5 / 10 kg, every body's mass x0.9 / x1.1, floor friction x0.7 / x0.5; level 0 of every axis
# is the baseline sweep. Latency stops at 1 ms: at 2 ms hqp_cam's trial at 344 N neither falls
# nor settles in 24 s (undecided, which a sweep refuses), from 3 ms the unpushed walk falls
# (reports/reality_gap). Resumable: rerun the same command (the paper's push first).
# Then: camctl report FOLDER --out FOLDER. Usage: robustness.sh [FOLDER] [JOBS]
set -euo pipefail
out="${1:-reports/robustness}"
jobs="${2:-2}"
start=$(date +%s)
ALL=controller=zmp_only,qp_cam,hqp_cam
SEEDS=sim.seed=0,1,2,3,4
mass() { echo "robot.mismatch.torso.mass_scale=$1 robot.mismatch.arms.mass_scale=$1 robot.mismatch.legs.mass_scale=$1"; }
# name | overrides | extra axis
axes=(
  "baseline||"
  "noise_1x|sensing=typical|$SEEDS"
  "noise_2x|sensing=typical_2x|$SEEDS"
  "delay||sensing.delay_ticks=2"
  "payload||robot.mismatch.payload_kg=5,10"
  "mass_0.9|$(mass 0.9)|"
  "mass_1.1|$(mass 1.1)|"
  "friction||robot.mismatch.friction_scale=0.7,0.5"
)
pushes=(
  "paper|"
  "atlas_135|push.step=3 push.phase=0.29 push.azimuth_deg=135"
)
for p in "${pushes[@]}"; do
  IFS='|' read -r push push_overrides <<< "$p"
  for a in "${axes[@]}"; do
    IFS='|' read -r name overrides extra <<< "$a"
    # shellcheck disable=SC2086  # the overrides are words
    camctl sweep $push_overrides $overrides --axis "$ALL" ${extra:+--axis "$extra"} \
      --jobs "$jobs" -q --out "$out/$push/$name" | tail -n 1
  done
done
echo "robustness: $(( $(date +%s) - start )) s -> $out"
