# CP feedback, Algorithm 1 and ZMP control as the authors ran them (fact sheet sections 3-6).
cp_gain_x: 1.4                  # dp_c = (1 - k_p/omega) (xi - xi_ref)
cp_gain_y: 1.3
cp_velocity_cutoff_hz: 6.0
com_feedback_gain: 0.7          # pelvis target = pelvis + 0.7 (c_ref - shift - c)
pelvis_height_m: 0.77172        # pelvis above the support ankle
pelvis_pitch_gain_per_s: 1.5
leg_blend_s: 1.0
support_switch_blend_s: 0.05  # support-frame offset blend at a stance change (authors: 0.05 s in x)
thigh_m: 0.35
shank_m: 0.35
cmp:                            # Algorithm 1
  foot_toe_m: 0.18              # sole extents around the ankle at foot_scale 1
  foot_heel_m: 0.12
  foot_half_width_m: 0.065
  margin_ratio: 0.8             # support margin = 80 % of the foot extents
  margin_scales_with_foot: true # the authors' code had no foot-scaling parameter
  torque_cap_nm: 20.0           # |dtau| cap through the dp_c pre-clip
  cam_cap_nms: 15.0             # |h_des| cap per component
  damping_gain_per_s: 7.0       # k_d
  damping_limit: authors        # x damping-torque limit: physical | authors | mirrored | off
  damping_limit_y: "off"        # y: physical | mirrored | off (the authors' code has it commented out)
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
  admittance_moment_point: sole # sole | sensor (the authors: the raw F/T moment, 6.85 cm above the sole)
  ankle_feedforward: true       # F dp_z added to the ankle PD torque
  com_shift: true
  com_shift_gain_x: [0.0083, 0.19]
  com_shift_gain_y: [-0.375, 0.125]
  com_shift_ff: [1.008, 0.625]
  com_shift_cutoff_hz: [3.0, 6.0]
  com_shift_limit_m: [0.02, 0.03]
  com_shift_scale: [0.15, 0.6]
