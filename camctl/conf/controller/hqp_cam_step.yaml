# @package _global_
# hqp_cam with stepping (not in the paper; its future work): the ankle, the CAM and the next
# step's landing and touchdown time from the measured CP (walking.step_adjustment.*).
defaults:
  - /controller/hqp_cam@controller
controller:
  name: hqp_cam_step
walking:
  step_adjustment:
    enabled: true
