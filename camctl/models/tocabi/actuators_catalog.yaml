# Per-joint torque limits (N m) and harmonic-drive friction classes of the newest public TOCABI
# model (saga0619/dyros_tocabi_v2, 2023), selectable with robot.actuators=catalog. The paper's
# simulations used the older model: every motor +-300 N m, damping 1, friction loss 4 (legs) / 1.
classes:  # damping N m s/rad, frictionloss N m; rated torque in the comment
  shg20_100_2so: {damping: 0.0248, frictionloss: 9.9}     # 52 N m
  shd20_100_2sh: {damping: 0.0161, frictionloss: 22.0}    # 28 N m
  shg25_100_2so: {damping: 0.0417, frictionloss: 14.0}    # 87 N m
  shg17_100_2so: {damping: 0.0148, frictionloss: 6.5}     # 31 N m
  shg14_100_2so: {damping: 0.0047, frictionloss: 3.7}     # 10 N m
  csf_11_100_2xh_f: {damping: 0.0029, frictionloss: 1.5}  # 5 N m
joints:
  L_HipYaw_Joint: {torque_limit_nm: 333, class: shg20_100_2so}
  L_HipRoll_Joint: {torque_limit_nm: 232, class: shg20_100_2so}
  L_HipPitch_Joint: {torque_limit_nm: 263, class: shg20_100_2so}
  L_Knee_Joint: {torque_limit_nm: 289, class: shg20_100_2so}
  L_AnklePitch_Joint: {torque_limit_nm: 222, class: shg20_100_2so}
  L_AnkleRoll_Joint: {torque_limit_nm: 166, class: shd20_100_2sh}
  R_HipYaw_Joint: {torque_limit_nm: 333, class: shg20_100_2so}
  R_HipRoll_Joint: {torque_limit_nm: 232, class: shg20_100_2so}
  R_HipPitch_Joint: {torque_limit_nm: 263, class: shg20_100_2so}
  R_Knee_Joint: {torque_limit_nm: 289, class: shg20_100_2so}
  R_AnklePitch_Joint: {torque_limit_nm: 222, class: shg20_100_2so}
  R_AnkleRoll_Joint: {torque_limit_nm: 166, class: shd20_100_2sh}
  Waist1_Joint: {torque_limit_nm: 303, class: shg25_100_2so}
  Waist2_Joint: {torque_limit_nm: 303, class: shg25_100_2so}
  Upperbody_Joint: {torque_limit_nm: 303, class: shg25_100_2so}
  L_Shoulder1_Joint: {torque_limit_nm: 64, class: shg17_100_2so}
  L_Shoulder2_Joint: {torque_limit_nm: 64, class: shg17_100_2so}
  L_Shoulder3_Joint: {torque_limit_nm: 64, class: shg17_100_2so}
  L_Armlink_Joint: {torque_limit_nm: 64, class: shg17_100_2so}
  L_Elbow_Joint: {torque_limit_nm: 23, class: shg14_100_2so}
  L_Forearm_Joint: {torque_limit_nm: 23, class: shg14_100_2so}
  L_Wrist1_Joint: {torque_limit_nm: 10, class: csf_11_100_2xh_f}
  L_Wrist2_Joint: {torque_limit_nm: 10, class: csf_11_100_2xh_f}
  Neck_Joint: {torque_limit_nm: 10, class: csf_11_100_2xh_f}
  Head_Joint: {torque_limit_nm: 10, class: csf_11_100_2xh_f}
  R_Shoulder1_Joint: {torque_limit_nm: 64, class: shg17_100_2so}
  R_Shoulder2_Joint: {torque_limit_nm: 64, class: shg17_100_2so}
  R_Shoulder3_Joint: {torque_limit_nm: 64, class: shg17_100_2so}
  R_Armlink_Joint: {torque_limit_nm: 64, class: shg17_100_2so}
  R_Elbow_Joint: {torque_limit_nm: 23, class: shg14_100_2so}
  R_Forearm_Joint: {torque_limit_nm: 23, class: shg14_100_2so}
  R_Wrist1_Joint: {torque_limit_nm: 10, class: csf_11_100_2xh_f}
  R_Wrist2_Joint: {torque_limit_nm: 10, class: csf_11_100_2xh_f}
