# No push.
force_n: 0.0
direction: [-1.0, 0.0, 0.0]
start_s: 0.0
duration_s: 0.0
body: base_link
