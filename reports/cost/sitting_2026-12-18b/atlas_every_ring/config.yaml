robot:
  model: tocabi
  foot_scale: 1.0
  actuators: paper_era
  keyframe: front
  inertials: paper_era
  mismatch:
    torso:
      mass_scale: 1.0
      com_offset_m:
      - 0.0
      - 0.0
      - 0.0
    arms:
      mass_scale: 1.0
      com_offset_m:
      - 0.0
      - 0.0
      - 0.0
    legs:
      mass_scale: 1.0
      com_offset_m:
      - 0.0
      - 0.0
      - 0.0
    inertia_scale: 1.0
    payload_kg: 0.0
    payload_pos_m:
    - 0.0
    - 0.0
    - 0.0
    friction_scale: 1.0
    damping_scale: 1.0
    frictionloss_scale: 1.0
    armature_kgm2: 0.0
    torque_limit_scale: 1.0
sim:
  dt_s: 0.0005
  duration_s: 24.0
  log_every: 10
  snapshot_times_s:
  - 7.4
  - 7.7
  - 8.0
  - 8.4
  - 8.9
  - 9.6
  pose_fps: 30.0
  seed: 0
  fall:
    min_pelvis_height_m: 0.55
    max_trunk_tilt_deg: 45.0
    non_sole_contact: true
  verdict:
    stop: false
    check_every_s: 0.01
    past_recovery_margin_m: 0.1
    settled_window_s: 1.1
    settled_cp_error_m: 0.05
    unpushed_window_s: 1.1
    unpushed_m: 0.02
    unpushed_m_s: 0.05
    unpushed_nms: 2.0
    unpushed_horizon_s: 5.0
sensing:
  delay_ticks: 0
  imu_orientation_rad:
    noise: 0.0
    bias: 0.0
  imu_angular_velocity_rad_s:
    noise: 0.0
    bias: 0.0
  encoder_position_rad:
    noise: 0.0
    bias: 0.0
  joint_velocity: simulator
  joint_velocity_cutoff_hz: 100.0
  ft_force_n:
    noise: 0.0
    bias: 0.0
  ft_moment_nm:
    noise: 0.0
    bias: 0.0
push:
  force_n: 350.0
  impulse_ns: null
  profile: rect
  direction:
  - -1.0
  - 0.0
  - 0.0
  azimuth_deg: null
  start_s: 7.5
  step: null
  phase: 0.0
  duration_s: 0.1
  body: base_link
  pendulum:
    mass_kg: 10.2
    radius_m: 0.0677
    rod_length_m: 1.0
    drop_height_m: 0.33
    strike_height_m: 0.0
    solref:
    - 0.005
    - 1.0
    restitution: null
    solimp:
    - 0.9
    - 0.95
    - 0.001
    - 0.5
    - 2.0
    friction:
    - 1.0
    - 0.005
    - 0.0001
    catch: true
    catch_after_s: 0.02
controller:
  name: hqp_cam
  gravity_compensation: true
  upper_body_init_deg:
    Waist2_Joint: 0.0
    Upperbody_Joint: 0.0
    L_Shoulder2_Joint: 10.0
    L_Shoulder3_Joint: 70.0
    L_Elbow_Joint: -90.0
    R_Shoulder2_Joint: -10.0
    R_Shoulder3_Joint: -70.0
    R_Elbow_Joint: 90.0
  cam:
    w_cam: 2500.0
    w_q: 50.0
    w_init: 2500.0
    k_init_per_s: 20.0
    k_q_per_s: 50.0
    velocity_limit_rad_s: 9.42477796076938
    soft_ranges_deg:
      Waist2_Joint:
      - -20.0
      - 20.0
      Upperbody_Joint:
      - -20.0
      - 20.0
      L_Shoulder2_Joint:
      - -40.0
      - 40.0
      L_Shoulder3_Joint:
      - 30.0
      - 80.0
      L_Elbow_Joint:
      - -110.0
      - 40.0
      R_Shoulder2_Joint:
      - -40.0
      - 40.0
      R_Shoulder3_Joint:
      - -80.0
      - -30.0
      R_Elbow_Joint:
      - -40.0
      - 110.0
    eps_max_nms: 0.4
    eps_h_min_nms: 1.0
    eps_h_max_nms: 3.0
    on_failure: hold
    a_cam: cmm
gains:
  joints:
    L_HipYaw_Joint:
    - 1800.0
    - 70.0
    L_HipRoll_Joint:
    - 2100.0
    - 90.0
    L_HipPitch_Joint:
    - 2100.0
    - 90.0
    L_Knee_Joint:
    - 2100.0
    - 90.0
    L_AnklePitch_Joint:
    - 2100.0
    - 90.0
    L_AnkleRoll_Joint:
    - 2100.0
    - 90.0
    R_HipYaw_Joint:
    - 1800.0
    - 70.0
    R_HipRoll_Joint:
    - 2100.0
    - 90.0
    R_HipPitch_Joint:
    - 2100.0
    - 90.0
    R_Knee_Joint:
    - 2100.0
    - 90.0
    R_AnklePitch_Joint:
    - 2100.0
    - 90.0
    R_AnkleRoll_Joint:
    - 2100.0
    - 90.0
    Waist1_Joint:
    - 6000.0
    - 200.0
    Waist2_Joint:
    - 10000.0
    - 100.0
    Upperbody_Joint:
    - 10000.0
    - 100.0
    L_Shoulder1_Joint:
    - 2000.0
    - 20.0
    L_Shoulder2_Joint:
    - 3000.0
    - 20.0
    L_Shoulder3_Joint:
    - 2000.0
    - 20.0
    L_Armlink_Joint:
    - 2000.0
    - 20.0
    L_Elbow_Joint:
    - 125.0
    - 2.5
    L_Forearm_Joint:
    - 125.0
    - 2.0
    L_Wrist1_Joint:
    - 25.0
    - 2.0
    L_Wrist2_Joint:
    - 25.0
    - 2.0
    Neck_Joint:
    - 50.0
    - 2.0
    Head_Joint:
    - 50.0
    - 2.0
    R_Shoulder1_Joint:
    - 2000.0
    - 20.0
    R_Shoulder2_Joint:
    - 3000.0
    - 20.0
    R_Shoulder3_Joint:
    - 2000.0
    - 20.0
    R_Armlink_Joint:
    - 2000.0
    - 20.0
    R_Elbow_Joint:
    - 125.0
    - 2.5
    R_Forearm_Joint:
    - 125.0
    - 2.0
    R_Wrist1_Joint:
    - 25.0
    - 2.0
    R_Wrist2_Joint:
    - 25.0
    - 2.0
walking:
  stand_s: 4.0
  step_s: 1.1
  dsp_start_s: 0.23
  dsp_end_s: 0.23
  n_steps: 16
  swing_height_m: 0.055
  zmp_inward_offset_m: 0.01
  preview_com_height_m: 0.71
  preview_horizon_s: 1.6
  preview_gravity_mps2: 9.81
  preview_q_e: 1.0
  preview_r: 1.0e-06
  step_adjustment:
    enabled: false
    trigger: cp_error
    trigger_cp_error_m: 0.03
    length_fwd_m: 0.3
    length_back_m: 0.3
    width_min_m: 0.18
    width_max_m: 0.4
    ssp_min_s: 0.3
    ssp_max_s: 0.8
    swing_left_min_s: 0.15
    swing_speed_max_m_s: 0.0
    swing_speed_lateral_max_m_s: 0.0
    w_step: 1.0
    w_timing: 0.01
    w_offset: 100.0
    replan_tolerance_m: 0.002
    replan_tolerance_ticks: 1
    cam_handoff: false
balance:
  cp_gain_x: 1.4
  cp_gain_y: 1.3
  cp_velocity_cutoff_hz: 6.0
  com_feedback_gain: 0.7
  pelvis_height_m: 0.77172
  pelvis_pitch_gain_per_s: 1.5
  leg_blend_s: 1.0
  support_switch_blend_s: 0.05
  thigh_m: 0.35
  shank_m: 0.35
  cmp:
    foot_toe_m: 0.18
    foot_heel_m: 0.12
    foot_half_width_m: 0.065
    margin_ratio: 0.8
    margin_scales_with_foot: true
    torque_cap_nm: 20.0
    cam_cap_nms: 15.0
    damping_gain_per_s: 7.0
    damping_limit: authors
    damping_limit_y: 'off'
  zmp:
    force_gain_m_per_ns: 0.0005
    force_leak_per_s: 3.0
    force_limit_m: 0.02
    admittance_gain: 0.2
    admittance_leak_per_s: 10.0
    admittance_leak_swing_per_s: 50.0
    admittance_limit_rad: 0.15
    moment_limit_nm: 100.0
    moment_cutoff_hz: 6.0
    admittance_moment_point: sole
    ankle_feedforward: true
    com_shift: true
    com_shift_gain_x:
    - 0.0083
    - 0.19
    com_shift_gain_y:
    - -0.375
    - 0.125
    com_shift_ff:
    - 1.008
    - 0.625
    com_shift_cutoff_hz:
    - 3.0
    - 6.0
    com_shift_limit_m:
    - 0.02
    - 0.03
    com_shift_scale:
    - 0.15
    - 0.6
solver:
  name: daqp
sweep:
  axes:
    controller:
    - zmp_only
    - qp_cam
    - hqp_cam
    push.step:
    - 3
    push.phase:
    - 0.1
    - 0.29
    - 0.5
    - 0.97273
    push.azimuth_deg:
    - 0
    - 45
    - 90
    - 135
    - 180
    - 225
    - 270
    - 315
  key: push.force_n
  lo: 30.0
  hi: 800.0
  resolution: 2.0
  split: 0.7
  neighbourhood:
  - 5.0
  - 10.0
  neighbourhood_reuse: true
  fall_rate_per_s: 3.0
  branch: true
  guess: neighbours
  guess_step: 0.04
  early_stop: true
  jobs: 0
  executor: local
  scheduler: ''
  retries: 1
  seeds_until_width: 0.0
  seeds_min: 3
  scan: false

# axes
axes:
  controller:
  - zmp_only
  - qp_cam
  - hqp_cam
  push.step:
  - 3
  push.phase:
  - 0.1
  - 0.29
  - 0.5
  - 0.97273
  push.azimuth_deg:
  - 0
  - 45
  - 90
  - 135
  - 180
  - 225
  - 270
  - 315
