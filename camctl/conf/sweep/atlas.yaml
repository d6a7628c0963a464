# The push-recovery atlas (experiments/atlas.sh): the max withstood 0.1 s pelvis push over push
# direction x gait phase, per controller, foot 1.0, to 2 N.
# Onsets are phases of step 3 (lift-off 6.43 s, touch-down 7.07 s, next lift-off 7.53 s):
# 0.1, 0.29 and 0.5 are early, mid and late single support; 0.97273 is 7.5 s, the paper's onset,
# in the double support just before step 4 lifts off. Azimuth 0 is +x (forward), 90 is +y
# (left), 180 the paper's -x push.
axes:
  controller: [zmp_only, qp_cam, hqp_cam]
  push.step: [3]
  push.phase: [0.1, 0.29, 0.5, 0.97273]
  push.azimuth_deg: [0, 45, 90, 135, 180, 225, 270, 315]
lo: 30.0             # evaluated if the answer reaches it
hi: 800.0            # evaluated if the answer reaches it
resolution: 2.0
split: 0.7
neighbourhood: [5.0, 10.0]
neighbourhood_reuse: true   # an inner offset whose ring already holds a trial is not re-run
fall_rate_per_s: 3.0        # bracket probes where the nearest falls' times point; 0: at split
branch: true
guess: neighbours      # cells open in grid order, each from its done neighbours' thresholds; none: all at once
guess_step: 0.04       # the first step away from the guess, as a fraction of it
early_stop: true       # end each trial at its early verdict; false: an audit (every trial to its end)
jobs: 0
executor: local
scheduler: ""
retries: 1
seeds_until_width: 0.0  # > 0: a sim.seed group stops once its F50 interval is this narrow
seeds_min: 3            # seeds every such group runs first
