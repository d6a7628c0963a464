# The authors' simulation gains with the elbows as stiff as the other arm joints (2000 / 20,
# the Shoulder1/Shoulder3/Armlink set) instead of 125 / 2.5: for the ablation of how well the
# soft elbows track the CAM commands.
defaults:
  - authors_sim
  - _self_
joints:
  L_Elbow_Joint: [2000.0, 20.0]
  R_Elbow_Joint: [2000.0, 20.0]
