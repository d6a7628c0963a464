# The paper's Table I: the largest -x push (0.1 s from 7.5 s) survived, to 1 N, per controller
# and foot size. Any config key can be an axis; values are override values.
axes:
  controller: [zmp_only, qp_cam, hqp_cam]
  robot.foot_scale: [1.0, 0.85, 0.7]
lo: 150.0            # a force every cell should survive (evaluated if the answer reaches it)
hi: 600.0            # a force every cell should fall under (evaluated if the answer reaches it)
resolution: 1.0
split: 0.7             # probe at 70 % of the bracket: more falls, which end early; same answer
neighbourhood: [5.0, 10.0]   # re-checked around the threshold to expose non-monotone outcomes
neighbourhood_reuse: true   # an inner offset whose ring already holds a trial is not re-run
fall_rate_per_s: 3.0        # bracket probes where the nearest falls' times point; 0: at split
branch: true           # simulate each cell's walk up to the push once and branch every force
guess: neighbours      # cells open in grid order, each from its done neighbours' thresholds; none: all at once
guess_step: 0.04       # the first step away from the guess, as a fraction of it
early_stop: true       # end each trial at its early verdict; false: an audit (every trial to its end)
jobs: 0                # local worker processes; 0 = the number of cores
executor: local        # local | dask
scheduler: ""          # dask scheduler address; empty = a LocalCluster on this machine
retries: 1             # dask: a trial whose worker died is retried this many times
seeds_until_width: 0.0  # > 0: a sim.seed group stops once its F50 interval is this narrow
seeds_min: 3            # seeds every such group runs first
