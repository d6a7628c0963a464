# 2 kHz headless MuJoCo, as the authors ran it (0.5 ms step; solver options in the MJCF).
dt_s: 0.0005
duration_s: 24.0
log_every: 10            # time-series decimation: one row every 10 ticks (200 Hz)
fall:
  min_pelvis_height_m: 0.55
  max_trunk_tilt_deg: 45.0
  non_sole_contact: true
