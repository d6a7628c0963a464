# How hard a pendulum each controller withstands (experiments/pendulum.sh): the paper's rig
# (push=pendulum_paper: 10.2 kg, struck front to back in the 4th single support, with
# walking=paper_timing), its drop height searched to 1 cm. The rod is 1 m: drops below 2 m.
axes:
  controller: [zmp_only, qp_cam, hqp_cam]
key: push.pendulum.drop_height_m
lo: 0.05             # evaluated if the answer reaches it
hi: 1.9              # evaluated if the answer reaches it
resolution: 0.01
split: 0.7
neighbourhood: [0.05, 0.1]
neighbourhood_reuse: true   # an inner offset whose ring already holds a trial is not re-run
fall_rate_per_s: 3.0        # bracket probes where the nearest falls' times point; 0: at split
branch: true
guess: neighbours
guess_step: 0.04
early_stop: true
jobs: 0
executor: local
scheduler: ""
retries: 1
seeds_until_width: 0.0  # > 0: a sim.seed group stops once its F50 interval is this narrow
seeds_min: 3            # seeds every such group runs first
