# QP-CAM weight-ratio ablation: w_cam : w_init = 5:1.
defaults:
  - qp_cam
cam:
  w_cam: 12500.0
