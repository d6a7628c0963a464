#!/usr/bin/env bash
# Why camctl's CAM gain over zmp_only is smaller than the paper's: one factor changed per row,
# each row a max-force sweep to 1 N with 24 s trials, at foot x1.0 and x0.7 (and a two-factor
# block at x0.85). zmp_only runs only in rows whose factor can change it: every other factor
# acts on the CAM path alone and leaves zmp_only's trials unchanged (tests/test_factors.py).
# Row 13 is the later public model as published (its inertials and its actuators); rows 14 and
# 19 take its actuators and its inertials (a heavier head) one at a time. Row 20 takes together
# the four factors that each helped (damping limit physical, torque cap 40 N m, waist pitch
# +-40 deg, wide arm ranges).
# Rows run two at a time on one core each; every row resumes, so the study may be continued
# later by rerunning this script. About 1 hour on a 2-core machine.
# Then: camctl report reports/ablation --out reports/ablation (table.md, factors.csv, factors.png).
set -euo pipefail
out=${1:-reports/ablation}
logs=${TMPDIR:-/tmp}/camctl-ablation-logs
mkdir -p "$out" "$logs"
ALL=zmp_only,qp_cam,hqp_cam
WIDE_ARMS="controller.cam.soft_ranges_deg.L_Shoulder2_Joint=[-90,90] \
controller.cam.soft_ranges_deg.R_Shoulder2_Joint=[-90,90] \
controller.cam.soft_ranges_deg.L_Shoulder3_Joint=[0,110] \
controller.cam.soft_ranges_deg.R_Shoulder3_Joint=[-110,0] \
controller.cam.soft_ranges_deg.L_Elbow_Joint=[-150,90] \
controller.cam.soft_ranges_deg.R_Elbow_Joint=[-90,150]"
# name | controllers | feet | overrides (the factor)
rows=(
  "01_defaults|$ALL|1.0,0.7|"
  "02_damping_physical|qp_cam,hqp_cam|1.0,0.7|balance.cmp.damping_limit=physical"
  "03_damping_mirrored|qp_cam,hqp_cam|1.0,0.7|balance.cmp.damping_limit=mirrored"
  "04_damping_off|qp_cam,hqp_cam|1.0,0.7|balance.cmp.damping_limit=off"
  "05_a_cam_authors|hqp_cam|1.0,0.7|controller.cam.a_cam=authors"
  "06_torque_cap_40|hqp_cam|1.0,0.7|balance.cmp.torque_cap_nm=40"
  "07_waist_30|qp_cam,hqp_cam|1.0,0.7|controller.cam.soft_ranges_deg.Waist2_Joint=[-30,30]"
  "08_waist_40|qp_cam,hqp_cam|1.0,0.7|controller.cam.soft_ranges_deg.Waist2_Joint=[-40,40]"
  "09_arms_wide|qp_cam,hqp_cam|1.0,0.7|$WIDE_ARMS"
  "10_velocity_2pi|hqp_cam|1.0,0.7|controller.cam.velocity_limit_rad_s=6.283185307179586"
  "11_k_q_30|hqp_cam|1.0,0.7|controller.cam.k_q_per_s=30"
  "12_elbows_stiff|zmp_only,hqp_cam|1.0,0.7|gains=stiff_elbows"
  "13_model_latest|zmp_only,hqp_cam|1.0,0.7|robot=tocabi_latest"
  "14_actuators_catalog|zmp_only,hqp_cam|1.0,0.7|robot.actuators=catalog"
  "15_admittance_sensor|zmp_only,hqp_cam|1.0,0.7|balance.zmp.admittance_moment_point=sensor"
  "16_block_waist_20|zmp_only,hqp_cam|0.85|"
  "17_block_waist_30|hqp_cam|0.85|controller.cam.soft_ranges_deg.Waist2_Joint=[-30,30]"
  "18_block_waist_40|hqp_cam|0.85|controller.cam.soft_ranges_deg.Waist2_Joint=[-40,40]"
  "19_inertials_latest|zmp_only,hqp_cam|1.0,0.7|robot.inertials=latest"
  "20_four_factors|qp_cam,hqp_cam|1.0,0.7|balance.cmp.damping_limit=physical \
balance.cmp.torque_cap_nm=40 controller.cam.soft_ranges_deg.Waist2_Joint=[-40,40] $WIDE_ARMS"
)
run_row() {
  local name controllers feet overrides
  IFS='|' read -r name controllers feet overrides <<< "$1"
  # shellcheck disable=SC2086  # the overrides are words
  if camctl sweep $overrides --axis "controller=$controllers" --axis "robot.foot_scale=$feet" \
      --jobs 1 --out "$2/$name" > "$3/$name.log" 2>&1; then
    echo "ablation: $name done ($(tail -n 1 "$3/$name.log"))"
  else
    echo "ablation: $name FAILED, see $3/$name.log" >&2
    return 1
  fi
}
export -f run_row
start=$(date +%s)
printf '%s\n' "${rows[@]}" | xargs -d '\n' -P 2 -I{} bash -c 'run_row "$1" "$2" "$3"' _ {} "$out" "$logs"
camctl report "$out" --out "$out" > /dev/null
echo "ablation: $(( $(date +%s) - start )) s -> $out/table.md"
