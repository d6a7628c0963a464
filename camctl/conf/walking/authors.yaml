# In-place walking as the authors ran it (fact sheet section 2): 4 s stand, 16 steps of 1.1 s,
# SSP 0.64 s / DSP 0.46 s (0.23 s at each end of a step), 5.5 cm swing, 1 cm inward ZMP offset,
# preview control on a 0.71 m cart-table with a 1.6 s horizon (Qe 1, R 1e-6, g 9.81 as coded).
stand_s: 4.0
step_s: 1.1
dsp_start_s: 0.23
dsp_end_s: 0.23
n_steps: 16
swing_height_m: 0.055
zmp_inward_offset_m: 0.01
preview_com_height_m: 0.71
preview_horizon_s: 1.6
preview_gravity_mps2: 9.81
preview_q_e: 1.0
preview_r: 1.0e-6
