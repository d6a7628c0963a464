# The paper's Fig. 6 push: 350 N backward (-x) at the pelvis for 0.1 s from 7.5 s.
force_n: 350.0
direction: [-1.0, 0.0, 0.0]
start_s: 7.5
duration_s: 0.1
body: base_link
