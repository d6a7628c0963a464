# The authors' simulation gains with the arms of their January 2022 code (SIM-0125, where the
# 1:1 QP ran): Shoulder1/2/3 and Armlink 200 / 400 / 200 / 200 with kv 7 / 5 / 2.5 / 2.5
# (raised to 2000 / 3000 / 2000 / 2000 with kv 20 on 18 March; fact sheet section 8).
defaults:
  - authors_sim
  - _self_
joints:
  L_Shoulder1_Joint: [200.0, 7.0]
  L_Shoulder2_Joint: [400.0, 5.0]
  L_Shoulder3_Joint: [200.0, 2.5]
  L_Armlink_Joint: [200.0, 2.5]
  R_Shoulder1_Joint: [200.0, 7.0]
  R_Shoulder2_Joint: [400.0, 5.0]
  R_Shoulder3_Joint: [200.0, 2.5]
  R_Armlink_Joint: [200.0, 2.5]
