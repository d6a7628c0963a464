# The controller reads the simulator's exact state and its torques act at once, as the authors ran it.
delay_ticks: 0
imu_orientation_rad: {noise: 0.0, bias: 0.0}
imu_angular_velocity_rad_s: {noise: 0.0, bias: 0.0}
encoder_position_rad: {noise: 0.0, bias: 0.0}
joint_velocity: simulator
joint_velocity_cutoff_hz: 100.0
ft_force_n: {noise: 0.0, bias: 0.0}
ft_moment_nm: {noise: 0.0, bias: 0.0}
