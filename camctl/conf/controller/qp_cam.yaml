# The paper's QP-CAM baseline (eq. 12) at w_cam : w_init = 1:1, as in the authors' January
# 2022 1:1 variant (w_cam = w_init = 2500, w_q = 0, K_init 20, K_q 50).
defaults:
  - hqp_cam
name: qp_cam
cam:
  w_cam: 2500.0
  w_init: 2500.0
  w_q: 0.0
