# The paper's walking experiment (Section V-C): a 10.2 kg weight released 0.33 m above the
# collision point strikes the waist front to back at the lowest point of its arc, in the 4th
# single support. Onset: mid single support of step 4 (7.85 s with walking=paper_timing; the
# paper's Fig. 9 shows the impact "at approximately 8 s").
profile: pendulum
azimuth_deg: 180.0
step: 4
phase: 0.29545
body: base_link
pendulum:
  mass_kg: 10.2
  drop_height_m: 0.33
