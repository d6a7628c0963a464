# hqp_cam with both hands held still in the pelvis frame at the top of the stack (not in the
# paper): the same weights, gains and tolerance; see camctl/controllers/busy_arms.py.
defaults:
  - hqp_cam
name: busy_arms
