# QP-CAM weight-ratio ablation: w_cam : w_init = 10:1.
defaults:
  - qp_cam
cam:
  w_cam: 25000.0
