# @package _global_
# zmp_only with stepping (not in the paper; its future work): in single support the next step's
# landing and touchdown time come from the measured CP (walking.step_adjustment.*).
defaults:
  - /controller/zmp_only@controller
controller:
  name: zmp_step
walking:
  step_adjustment:
    enabled: true
