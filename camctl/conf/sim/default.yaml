# 2 kHz headless MuJoCo, as the authors ran it (0.5 ms step; solver options in the MJCF).
dt_s: 0.0005
duration_s: 24.0
log_every: 10            # time-series decimation: one row every 10 ticks (200 Hz)
snapshot_times_s: [7.4, 7.7, 8.0, 8.4, 8.9, 9.6]   # full poses saved for the report's snapshot strip
pose_fps: 30.0           # poses saved for camctl render (poses.csv); 0: none
seed: 0                 # seeds the trial's random draws (sensing noise and bias)
fall:
  min_pelvis_height_m: 0.55
  max_trunk_tilt_deg: 45.0
  non_sole_contact: true
verdict:                 # outcome: survived, fell, or undecided (neither fell nor settled by the end)
  stop: false            # end a trial at its first early verdict (camctl sweep sets it: sweep.early_stop)
  check_every_s: 0.01
  past_recovery_margin_m: 0.1    # early fall: CP this far outside the feet, beyond the CAM budget's reach
  settled_window_s: 1.1          # one step
  settled_cp_error_m: 0.05       # a settled end: |xi - xi_ref| below this over the last window
  unpushed_window_s: 1.1         # early survival: back within these of the unpushed walk for 1.1 s
  unpushed_m: 0.02
  unpushed_m_s: 0.05
  unpushed_nms: 2.0
  unpushed_horizon_s: 5.0        # the unpushed walk is simulated this long after the push (survivals settle within 4.5 s)
