#!/usr/bin/env bash
# Which imperfection of sensing=typical costs the most push resistance: each channel alone (the
# others ideal), zmp_only at foot 1.0, Table I's search to 1 N over five seeds; survival.csv per
# channel (F50, its interval, F10). Resumable. Usage: sensing_channels.sh [FOLDER] [JOBS]
set -euo pipefail
out="${1:-reports/reality_gap/channels}"
jobs="${2:-2}"
start=$(date +%s)
channels=(
  "imu_orientation:sensing.imu_orientation_rad.noise=0.001 sensing.imu_orientation_rad.bias=0.0044"
  "imu_angular_velocity:sensing.imu_angular_velocity_rad_s.noise=0.0028 sensing.imu_angular_velocity_rad_s.bias=0.0007"
  "encoder_position:sensing.encoder_position_rad.noise=0.000014 sensing.encoder_position_rad.bias=0.001"
  "joint_velocity_difference:sensing.joint_velocity=difference"
  "ft_force:sensing.ft_force_n.noise=0.5 sensing.ft_force_n.bias=2.0"
  "ft_moment:sensing.ft_moment_nm.noise=0.02 sensing.ft_moment_nm.bias=0.1"
)
for c in "${channels[@]}"; do
  name=${c%%:*}
  # shellcheck disable=SC2086  # the overrides are words
  camctl sweep controller=zmp_only ${c#*:} --axis sim.seed=0,1,2,3,4 --jobs "$jobs" -q \
    --out "$out/$name" | tail -n 1
done
echo "sensing_channels: $(( $(date +%s) - start )) s -> $out"
