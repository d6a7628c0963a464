# The paper's "ZMP only": CP feedback walking; h_des is computed and logged but not realised,
# the upper body holds the CAM initial pose (fact sheet 7.2).
name: zmp_only
gravity_compensation: true
upper_body_init_deg:
  Waist2_Joint: 0.0
  Upperbody_Joint: 0.0
  L_Shoulder2_Joint: 10.0
  L_Shoulder3_Joint: 70.0
  L_Elbow_Joint: -90.0
  R_Shoulder2_Joint: -10.0
  R_Shoulder3_Joint: -70.0
  R_Elbow_Joint: 90.0
