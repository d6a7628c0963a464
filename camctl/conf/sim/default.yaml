# 2 kHz headless MuJoCo, as the authors ran it (0.5 ms step; solver options in the MJCF).
dt_s: 0.0005
duration_s: 24.0
log_every: 10            # time-series decimation: one row every 10 ticks (200 Hz)
snapshot_times_s: [7.4, 7.7, 8.0, 8.4, 8.9, 9.6]   # full poses saved for the report's snapshot strip
fall:
  min_pelvis_height_m: 0.55
  max_trunk_tilt_deg: 45.0
  non_sole_contact: true
