# The paper's HQP-CAM (eqs. 13-14) as the authors ran it (fact sheet 7.2): level 1 tracks
# h_des (w_cam 2500, w_q 50), level 2 returns to the initial pose (K_init 20) while keeping
# A q_dot within +-eps(|h_des|) of level 1 (0.4 N m s below 1 N m s, 0 above 3 N m s).
defaults:
  - zmp_only
name: hqp_cam
cam:
  w_cam: 2500.0
  w_q: 50.0
  w_init: 2500.0
  k_init_per_s: 20.0
  k_q_per_s: 50.0
  velocity_limit_rad_s: 9.42477796076938   # 3 pi
  eps_max_nms: 0.4
  eps_h_min_nms: 1.0
  eps_h_max_nms: 3.0
  on_failure: hold
  a_cam: cmm        # cmm: Pinocchio's centroidal momentum matrix (paper) | authors: their mass-matrix formula
