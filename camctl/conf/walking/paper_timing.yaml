# The paper's rounded timing: SSP 0.65 s / DSP 0.45 s; everything else as the authors ran it.
defaults:
  - authors
dsp_start_s: 0.225
dsp_end_s: 0.225
