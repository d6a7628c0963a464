<!--
  TOCABI, camctl's own mesh-free model. Numbers (kinematics, masses, CoM offsets, inertias,
  joint ranges, damping, friction loss, actuator limits, solver options) are those of the
  public MuJoCo model the paper's simulations used; see README.md beside this file.
  Inertias are written as MuJoCo compiles them (balanceinertia), so that MuJoCo and
  Pinocchio see the same rigid bodies.
-->
<mujoco model="tocabi">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.0005" iterations="50" tolerance="1e-5" solver="Newton" jacobian="dense"
          cone="elliptic" noslip_iterations="30" noslip_tolerance="1e-5"/>
  <size njmax="8000" nconmax="4000"/>
  <visual>
    <quality shadowsize="2048" offsamples="16"/>
    <map stiffness="10" znear="0.05"/>
  </visual>

  <default>
    <motor ctrllimited="true" ctrlrange="-300 300"/>
    <geom friction="1 0.005 0.0001"/>
    <site type="sphere" group="4" rgba="0.1 0.1 0.9 1"/>
    <default class="leg">
      <joint damping="1" frictionloss="4"/>
    </default>
    <default class="waist">
      <joint damping="1" frictionloss="1"/>
    </default>
    <default class="upper">
      <joint damping="1" frictionloss="1"/>
    </default>
    <default class="sole">
      <geom rgba="0.10 0.10 0.10 1"/>
    </default>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.45 0.45 0.47" rgb2="0.55 0.55 0.57" width="512" height="512"/>
    <material name="floor" texture="grid" texrepeat="8 8" reflectance="0.1"/>
  </asset>

  <worldbody>
    <geom name="floor" type="plane" size="10 10 0.05" material="floor"/>
    <light directional="true" diffuse="0.8 0.8 0.8" pos="0 0 10" dir="0 0 -1"/>
    <light directional="true" diffuse="0.4 0.4 0.4" pos="10 0 3" dir="-1 0 -0.3"/>
    <body name="base_link">
      <inertial pos="0.07809 0 0.03985" quat="0.478118213 0.476462348 -0.522009847 0.521432954" mass="12.19525" diaginertia="0.144819698 0.10149188 0.0724004231"/>
      <freejoint name="root"/>
      <geom type="cylinder" size="0.045 0.044" pos="0.11 0 0.039" rgba="0.22 0.23 0.25 1"/>
      <geom type="cylinder" size="0.045 0.055" pos="0.11 0.1025 0.05" rgba="0.22 0.23 0.25 1"/>
      <geom type="cylinder" size="0.045 0.055" pos="0.11 -0.1025 0.05" rgba="0.22 0.23 0.25 1"/>
      <geom type="box" size="0.12 0.1525 0.025" pos="0.052 0 0.02" rgba="0.22 0.23 0.25 1"/>
      <geom type="box" size="0.05 0.13 0.05" pos="0.01 0 0.05" rgba="0.22 0.23 0.25 1"/>
      <site name="Pelvis_IMU" pos="0 0 0" size="0.005"/>
      <body name="L_HipRoll_Link" pos="0.11 0.1025 -0.1025">
        <inertial pos="-0.06477 0 0.05149" quat="-4.55674179e-06 0.706108867 4.55862978e-06 0.708103289" mass="2.679" diaginertia="0.114073333 0.114073333 0.114073333"/>
        <joint name="L_HipYaw_Joint" class="leg" axis="0 0 1" range="-3.14 3.14"/>
        <geom type="cylinder" size="0.045 0.04" pos="-0.1 0 0" quat="0.707106781 0 0.707106781 0" rgba="0.22 0.23 0.25 1"/>
        <geom type="box" size="0.077 0.05 0.01" pos="-0.016 0 0.085" rgba="0.22 0.23 0.25 1"/>
        <geom type="box" size="0.006 0.036 0.0475" pos="0.055 0 0.0475" rgba="0.22 0.23 0.25 1"/>
        <geom type="box" size="0.006 0.036 0.0475" pos="-0.087 0 0.0475" rgba="0.22 0.23 0.25 1"/>
        <body name="L_HipCenter_Link" pos="0 0 0">
          <inertial pos="-0.04801 0.0022 2e-05" quat="0.99998226 -0.00595644274 4.66878239e-06 5.27924566e-08" mass="2.67" diaginertia="0.124407 0.124407 0.124407"/>
          <joint name="L_HipRoll_Joint" class="leg" axis="1 0 0" range="-3.14 3.14"/>
          <geom type="box" size="0.05225 0.03 0.0475" pos="-0.0045 0 0" rgba="0.22 0.23 0.25 1"/>
          <body name="L_Thigh_Link" pos="0 0 0">
            <inertial pos="-0.00042 0.00032 -0.18904" quat="0.707067766 0.00145659066 -0.000977338805 0.707143618" mass="5.366" diaginertia="0.339106667 0.339106667 0.339106667"/>
            <joint name="L_HipPitch_Joint" class="leg" axis="0 1 0" range="-3.14 3.14"/>
            <geom type="cylinder" size="0.049 0.038815" pos="0 0 -0.35" quat="0.707106781 0.707106781 0 0" rgba="0.78 0.12 0.20 1"/>
            <geom type="cylinder" size="0.06 0.10875" pos="0 0 -0.1923" rgba="0.78 0.12 0.20 1"/>
            <body name="L_Knee_Link" pos="0 0 -0.35">
              <inertial pos="0.00429 -0.00214 -0.1428" quat="0.707066603 0.00548298207 0.00738884914 0.707087096" mass="3.883" diaginertia="0.238950333 0.238950333 0.238950333"/>
              <joint name="L_Knee_Joint" class="leg" axis="0 1 0" range="-3.14 3.14"/>
              <geom type="cylinder" size="0.06 0.1" pos="0 0 -0.175" rgba="0.78 0.12 0.20 1"/>
              <body name="L_AnkleCenter_Link" pos="0 0 -0.35">
                <inertial pos="-0.00419 0.0018 -0.0003" quat="0.498857513 0.50113971 0.501134275 0.498863319" mass="2.51" diaginertia="0.139900667 0.139900667 0.139900667"/>
                <joint name="L_AnklePitch_Joint" class="leg" axis="0 1 0" range="-3.14 3.14"/>
                <geom type="box" size="0.05225 0.03 0.0475" pos="-0.0045 0 0" rgba="0.22 0.23 0.25 1"/>
                <body name="L_AnkleRoll_Link" pos="0 0 0">
                  <inertial pos="-0.05196 5e-05 -0.0219" quat="0.707098018 0.707114282 0.000944800916 -0.000944796383" mass="1.26426" diaginertia="0.14449464 0.14449464 0.14449464"/>
                  <joint name="L_AnkleRoll_Joint" class="leg" axis="1 0 0" range="-3.14 3.14"/>
                  <geom type="cylinder" size="0.045 0.03125" pos="-0.08875 0 0" quat="0.707106781 0 -0.707106781 0" rgba="0.78 0.12 0.20 1"/>
                  <body name="L_Foot_Link" pos="0 0 0">
                    <inertial pos="0.0162 8e-05 -0.1209" quat="-0.000113184668 0.689894172 -0.000939844201 0.723909618" mass="2.326" diaginertia="0.0143213516 0.0126001347 0.00336104767"/>
                    <geom name="L_Sole_Box" class="sole" type="box" size="0.15 0.065 0.0135" pos="0.03 0 -0.145"/>
                    <site name="L_Sole" pos="0 0 -0.1585" size="0.005"/>
                    <geom type="cylinder" size="0.045 0.03125" pos="-0.08875 0 0" quat="0.707106781 0 -0.707106781 0" rgba="0.22 0.23 0.25 1"/>
                    <site name="LF_FT" pos="0 0 -0.09" size="0.005"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="R_HipRoll_Link" pos="0.11 -0.1025 -0.1025">
        <inertial pos="-0.06477 0 0.05149" quat="-4.55674179e-06 0.706108867 4.55862978e-06 0.708103289" mass="2.679" diaginertia="0.114073333 0.114073333 0.114073333"/>
        <joint name="R_HipYaw_Joint" class="leg" axis="0 0 1" range="-3.14 3.14"/>
        <geom type="cylinder" size="0.045 0.04" pos="-0.1 0 0" quat="0.707106781 0 0.707106781 0" rgba="0.22 0.23 0.25 1"/>
        <geom type="box" size="0.077 0.05 0.01" pos="-0.016 0 0.085" rgba="0.22 0.23 0.25 1"/>
        <geom type="box" size="0.006 0.036 0.0475" pos="0.055 0 0.0475" rgba="0.22 0.23 0.25 1"/>
        <geom type="box" size="0.006 0.036 0.0475" pos="-0.087 0 0.0475" rgba="0.22 0.23 0.25 1"/>
        <body name="R_HipCenter_Link" pos="0 0 0">
          <inertial pos="-0.04801 -0.0022 2e-05" quat="0.99998226 -0.00595644274 4.66878239e-06 5.27924566e-08" mass="2.67" diaginertia="0.124407 0.124407 0.124407"/>
          <joint name="R_HipRoll_Joint" class="leg" axis="1 0 0" range="-3.14 3.14"/>
          <geom type="box" size="0.05225 0.03 0.0475" pos="-0.0045 0 0" rgba="0.22 0.23 0.25 1"/>
          <body name="R_Thigh_Link" pos="0 0 0">
            <inertial pos="-0.00042 -0.00032 -0.18904" quat="0.707067766 0.00145659066 -0.000977338805 0.707143618" mass="5.366" diaginertia="0.339106667 0.339106667 0.339106667"/>
            <joint name="R_HipPitch_Joint" class="leg" axis="0 1 0" range="-3.14 3.14"/>
            <geom type="cylinder" size="0.049 0.038815" pos="0 0 -0.35" quat="0.707106781 0.707106781 0 0" rgba="0.78 0.12 0.20 1"/>
            <geom type="cylinder" size="0.06 0.10875" pos="0 0 -0.1923" rgba="0.78 0.12 0.20 1"/>
            <body name="R_Knee_Link" pos="0 0 -0.35">
              <inertial pos="0.00429 0.00214 -0.1428" quat="0.707066603 0.00548298207 0.00738884914 0.707087096" mass="3.883" diaginertia="0.238950333 0.238950333 0.238950333"/>
              <joint name="R_Knee_Joint" class="leg" axis="0 1 0" range="-3.14 3.14"/>
              <geom type="cylinder" size="0.06 0.1" pos="0 0 -0.175" rgba="0.78 0.12 0.20 1"/>
              <body name="R_AnkleCenter_Link" pos="0 0 -0.35">
                <inertial pos="-0.00419 -0.0018 -0.0003" quat="0.498857513 0.50113971 0.501134275 0.498863319" mass="2.51" diaginertia="0.139900667 0.139900667 0.139900667"/>
                <joint name="R_AnklePitch_Joint" class="leg" axis="0 1 0" range="-3.14 3.14"/>
                <geom type="box" size="0.05225 0.03 0.0475" pos="-0.0045 0 0" rgba="0.22 0.23 0.25 1"/>
                <body name="R_AnkleRoll_Link" pos="0 0 0">
                  <inertial pos="-0.05196 5e-05 -0.0219" quat="0.707098018 0.707114282 0.000944800916 -0.000944796383" mass="1.26426" diaginertia="0.14449464 0.14449464 0.14449464"/>
                  <joint name="R_AnkleRoll_Joint" class="leg" axis="1 0 0" range="-3.14 3.14"/>
                  <geom type="cylinder" size="0.045 0.03125" pos="-0.08875 0 0" quat="0.707106781 0 -0.707106781 0" rgba="0.78 0.12 0.20 1"/>
                  <body name="R_Foot_Link" pos="0 0 0">
                    <inertial pos="0.0162 8e-05 -0.1209" quat="-0.000113184668 0.689894172 -0.000939844201 0.723909618" mass="2.326" diaginertia="0.0143213516 0.0126001347 0.00336104767"/>
                    <geom name="R_Sole_Box" class="sole" type="box" size="0.15 0.065 0.0135" pos="0.03 0 -0.145"/>
                    <site name="R_Sole" pos="0 0 -0.1585" size="0.005"/>
                    <geom type="cylinder" size="0.045 0.03125" pos="-0.08875 0 0" quat="0.707106781 0 -0.707106781 0" rgba="0.22 0.23 0.25 1"/>
                    <site name="RF_FT" pos="0 0 -0.09" size="0.005"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="Waist1_Link" pos="0.11 0 0.1979">
        <inertial pos="0 0 -0.03647" quat="0.503316675 0.496679807 -0.503507834 0.496448743" mass="0.89722" diaginertia="0.337832978 0.337832978 0.337832978"/>
        <joint name="Waist1_Joint" class="waist" axis="0 0 1" range="-2.094 2.094"/>
        <geom type="cylinder" size="0.05 0.01" pos="0 0 -0.096" rgba="0.22 0.23 0.25 1"/>
        <geom type="box" size="0.047 0.065 0.005" pos="0 0 -0.081" rgba="0.22 0.23 0.25 1"/>
        <geom type="box" size="0.047 0.005 0.0455" pos="0 0.06 -0.0405" rgba="0.22 0.23 0.25 1"/>
        <geom type="box" size="0.047 0.005 0.0455" pos="0 -0.06 -0.0405" rgba="0.22 0.23 0.25 1"/>
        <body name="Waist2_Link" pos="0 0 0">
          <inertial pos="-0.00029 0 0" quat="0.500011174 0.499994545 0.499988255 0.500006026" mass="3.752" diaginertia="0.341763618 0.341763618 0.341763618"/>
          <joint name="Waist2_Joint" class="waist" axis="0 1 0" range="-2.094 2.094"/>
          <geom type="cylinder" size="0.055 0.05" pos="0 0 0" quat="0.707106781 0.707106781 0 0" rgba="0.22 0.23 0.25 1"/>
          <geom type="box" size="0.05 0.05 0.03" pos="0.02 0 0" rgba="0.22 0.23 0.25 1"/>
          <geom type="box" size="0.045 0.05 0.0455" pos="-0.02 0 0" rgba="0.22 0.23 0.25 1"/>
          <body name="Upperbody_Link" pos="0 0 0">
            <inertial pos="-0.07294 0 0.16798" quat="0.999908532 -0.000268354874 -0.0135222937 5.11666761e-05" mass="18.1338" diaginertia="0.563198 0.563198 0.563198"/>
            <joint name="Upperbody_Joint" class="waist" axis="-1 0 0" range="-2.094 2.094"/>
            <geom type="box" size="0.105 0.11 0.05" pos="-0.03 0 0.2" rgba="0.72 0.74 0.78 1"/>
            <geom type="box" size="0.105 0.055 0.035" pos="-0.03 0 0.115" rgba="0.72 0.74 0.78 1"/>
            <geom type="box" size="0.105 0.07 0.03" pos="-0.03 0 0.28" rgba="0.72 0.74 0.78 1"/>
            <geom type="box" size="0.06 0.035 0.07" pos="-0.08 0 0.32" rgba="0.72 0.74 0.78 1"/>
            <geom type="cylinder" size="0.04 0.035" pos="0.023 0.154 0.185" rgba="0.72 0.74 0.78 1"/>
            <geom type="cylinder" size="0.04 0.035" pos="0.023 -0.154 0.185" rgba="0.72 0.74 0.78 1"/>
            <body name="L_Shoulder1_Link" pos="0.023 0.154 0.2275">
              <inertial pos="-3e-05 0.00397 0.06029" quat="0.045399973 0.705652287 -0.0450955739 0.705662867" mass="1.6762" diaginertia="0.0630640933 0.0630640933 0.0630640933"/>
              <joint name="L_Shoulder1_Joint" class="upper" axis="0 0 1" range="-2.09 1.54"/>
              <geom type="cylinder" size="0.04 0.055" pos="0 0 0.05" rgba="0.72 0.74 0.78 1"/>
              <body name="L_Shoulder2_Link" pos="0 0.0341 0.065">
                <inertial pos="0.00107 0.0491 -1e-05" quat="0.501532795 0.498539753 0.498462591 0.501455896" mass="0.4016" diaginertia="0.0621111103 0.0621111103 0.0621111103"/>
                <joint name="L_Shoulder2_Joint" class="upper" axis="0 1 0" range="-3.14159 3.14159"/>
                <geom type="cylinder" size="0.04 0.025" pos="0 0.04 0" quat="0.707106781 0.707106781 0 0" rgba="0.72 0.74 0.78 1"/>
                <body name="L_Shoulder3_Link" pos="0 0.115 0">
                  <inertial pos="0.00262 0.04826 0.00023" quat="0.70565355 0.708556378 -0.000676994962 -0.000684588152" mass="2.90141" diaginertia="0.0676279323 0.0676279323 0.0676279323"/>
                  <joint name="L_Shoulder3_Joint" class="upper" axis="-1 0 0" range="-1.9199 1.9199"/>
                  <geom type="cylinder" size="0.04 0.06" pos="0 0.06 0" quat="0.707106781 0.707106781 0 0" rgba="0.72 0.74 0.78 1"/>
                  <geom type="cylinder" size="0.045 0.027" pos="0 0 0" quat="0.707106781 0 0.707106781 0" rgba="0.72 0.74 0.78 1"/>
                  <body name="L_Armlink_Link" pos="0 0.1281 0">
                    <inertial pos="-0.01896 0.11642 -0.0119" quat="0.535859127 0.462264344 0.460317895 0.535979578" mass="0.58517" diaginertia="0.0634591967 0.0634591967 0.0634591967"/>
                    <joint name="L_Armlink_Joint" class="upper" axis="0 1 0" range="-3.14159 3.14159"/>
                    <geom type="cylinder" size="0.04 0.08" pos="0 0.08 0" quat="0.707106781 0.707106781 0 0" rgba="0.72 0.74 0.78 1"/>
                    <body name="L_Elbow_Link" pos="0 0.207 -0.0325">
                      <inertial pos="-0.00136 0.05256 0.01764" quat="0.811557438 0.584270609 0.000347466472 0.00150313996" mass="2.06511" diaginertia="0.0212399433 0.0212399433 0.0212399433"/>
                      <joint name="L_Elbow_Joint" class="upper" axis="1 0 0" range="-3.14159 2.8"/>
                      <geom type="cylinder" size="0.04 0.04" pos="0 0.08 0.0325" quat="0.707106781 0.707106781 0 0" rgba="0.22 0.23 0.25 1"/>
                      <geom type="cylinder" size="0.04 0.04" pos="0 0 0" quat="0.707106781 0 0.707106781 0" rgba="0.22 0.23 0.25 1"/>
                      <geom type="cylinder" size="0.034 0.025" pos="0.003 0 0" quat="0.707106781 0 0.707106781 0" rgba="0.22 0.23 0.25 1"/>
                      <body name="L_Forearm_Link" pos="0 0.1244 0.0325">
                        <inertial pos="-0.01426 0.0767 0.00033" quat="0.474095882 0.525451255 0.524351439 0.473486687" mass="0.35234" diaginertia="0.0174031777 0.0174031777 0.0174031777"/>
                        <joint name="L_Forearm_Joint" class="upper" axis="0 1 0" range="-3.14159 3.14159"/>
                        <geom type="cylinder" size="0.04 0.05" pos="0 0.05 0" quat="0.707106781 0.707106781 0 0" rgba="0.72 0.74 0.78 1"/>
                        <geom type="cylinder" size="0.025 0.04" pos="0 0.1451 0" quat="0.707106781 0 0.707106781 0" rgba="0.72 0.74 0.78 1"/>
                        <body name="L_Wrist1_Link" pos="0 0.1451 0">
                          <inertial pos="-0.00158 0.02153 3e-05" quat="0.707954547 0.706257524 0.000583879541 0.000572515998" mass="0.70923" diaginertia="0.00542825333 0.00542825333 0.00542825333"/>
                          <joint name="L_Wrist1_Joint" class="upper" axis="1 0 0" range="-3.14159 3.14159"/>
                          <geom type="cylinder" size="0.02 0.03" pos="0 0.046 0" rgba="0.22 0.23 0.25 1"/>
                          <body name="L_Wrist2_Link" pos="0 0.046 0" quat="0 0 -0.707106781 0.707106781">
                            <inertial pos="0.00063 0.0636 0.00178" quat="0.5 0.5 -0.5 0.5" mass="0.1" diaginertia="0.00564673 0.00564673 0.00564673"/>
                            <joint name="L_Wrist2_Joint" class="upper" axis="0 1 0" range="-2.094 2.094"/>
                            <geom type="box" size="0.03 0.03 0.01" pos="0 0 -0.025" rgba="0.22 0.23 0.25 1"/>
                            <geom type="box" size="0.03 0.03 0.01" pos="0 0 -0.025" rgba="0.22 0.23 0.25 1"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
            <body name="Neck_Link" pos="-0.036 0 0.3795">
              <inertial pos="0 0 -0.0023" quat="0.635582961 0.664622383 -0.284995706 0.270349469" mass="0.248" diaginertia="5.85425959e-05 5.79996574e-05 3.64427467e-05"/>
              <joint name="Neck_Joint" class="upper" axis="0 0 1" range="-1.54 1.54"/>
              <body name="Head_Link" pos="0 0 0.0275">
                <inertial pos="-0.0036 0 0.1289" quat="0.686556335 0.0929367363 0.0744515122 0.717258764" mass="0.006332" diaginertia="0.0215995702 0.0203680817 0.014526294"/>
                <joint name="Head_Joint" class="upper" axis="0 1 0" range="-1.54 1.54"/>
                <geom type="box" size="0.08 0.06 0.086" pos="0.02 0 0.14" rgba="0.90 0.90 0.92 1"/>
              </body>
            </body>
            <body name="R_Shoulder1_Link" pos="0.023 -0.154 0.2275">
              <inertial pos="-3e-05 -0.00397 0.06029" quat="-0.045399973 0.705652287 0.0450955739 0.705662867" mass="1.6762" diaginertia="0.0630640933 0.0630640933 0.0630640933"/>
              <joint name="R_Shoulder1_Joint" class="upper" axis="0 0 1" range="-1.54 2.09"/>
              <geom type="cylinder" size="0.04 0.055" pos="0 0 0.05" rgba="0.72 0.74 0.78 1"/>
              <body name="R_Shoulder2_Link" pos="0 -0.0341 0.065">
                <inertial pos="0.00107 -0.0491 -1e-05" quat="0.501455896 0.498462591 0.498539753 0.501532795" mass="0.4016" diaginertia="0.0621111103 0.0621111103 0.0621111103"/>
                <joint name="R_Shoulder2_Joint" class="upper" axis="0 -1 0" range="-3.14159 3.14159"/>
                <geom type="cylinder" size="0.04 0.025" pos="0 -0.04 0" quat="0.707106781 0.707106781 0 0" rgba="0.72 0.74 0.78 1"/>
                <body name="R_Shoulder3_Link" pos="0 -0.115 0">
                  <inertial pos="0.00262 -0.04826 0.00023" quat="0.708556378 0.70565355 0.000684588152 0.000676994962" mass="2.90141" diaginertia="0.0676279323 0.0676279323 0.0676279323"/>
                  <joint name="R_Shoulder3_Joint" class="upper" axis="-1 0 0" range="-1.9199 1.9199"/>
                  <geom type="cylinder" size="0.04 0.06" pos="0 -0.06 0" quat="0.707106781 0.707106781 0 0" rgba="0.72 0.74 0.78 1"/>
                  <geom type="cylinder" size="0.045 0.027" pos="0 0 0" quat="0.707106781 0 0.707106781 0" rgba="0.72 0.74 0.78 1"/>
                  <body name="R_Armlink_Link" pos="0 -0.1281 0">
                    <inertial pos="-0.01896 -0.11642 -0.0119" quat="0.535979578 0.460317895 0.462264344 0.535859127" mass="0.58517" diaginertia="0.0634591967 0.0634591967 0.0634591967"/>
                    <joint name="R_Armlink_Joint" class="upper" axis="0 -1 0" range="-3.14159 3.14159"/>
                    <geom type="cylinder" size="0.04 0.08" pos="0 -0.08 0" quat="0.707106781 0.707106781 0 0" rgba="0.72 0.74 0.78 1"/>
                    <body name="R_Elbow_Link" pos="0 -0.207 -0.0325">
                      <inertial pos="-0.00136 -0.05256 0.01764" quat="0.584270609 0.811557438 -0.00150313996 -0.000347466472" mass="2.06511" diaginertia="0.0212399433 0.0212399433 0.0212399433"/>
                      <joint name="R_Elbow_Joint" class="upper" axis="1 0 0" range="-2.967 3.14159"/>
                      <geom type="cylinder" size="0.04 0.04" pos="0 -0.08 0.0325" quat="0.707106781 0.707106781 0 0" rgba="0.22 0.23 0.25 1"/>
                      <geom type="cylinder" size="0.04 0.04" pos="0 0 0" quat="0.707106781 0 0.707106781 0" rgba="0.22 0.23 0.25 1"/>
                      <geom type="cylinder" size="0.034 0.025" pos="0.003 0 0" quat="0.707106781 0 0.707106781 0" rgba="0.22 0.23 0.25 1"/>
                      <body name="R_Forearm_Link" pos="0 -0.1244 0.0325">
                        <inertial pos="-0.01426 -0.0767 0.00033" quat="0.473486687 0.524351439 0.525451255 0.474095882" mass="0.35234" diaginertia="0.0174031777 0.0174031777 0.0174031777"/>
                        <joint name="R_Forearm_Joint" class="upper" axis="0 -1 0" range="-3.14159 3.14159"/>
                        <geom type="cylinder" size="0.04 0.05" pos="0 -0.05 0" quat="0.707106781 0.707106781 0 0" rgba="0.72 0.74 0.78 1"/>
                        <geom type="cylinder" size="0.025 0.04" pos="0 -0.1451 0" quat="0.707106781 0 0.707106781 0" rgba="0.72 0.74 0.78 1"/>
                        <body name="R_Wrist1_Link" pos="0 -0.1451 0">
                          <inertial pos="-0.00158 -0.02153 3e-05" quat="0.706257524 0.707954547 -0.000572515998 -0.000583879541" mass="0.70923" diaginertia="0.00542825333 0.00542825333 0.00542825333"/>
                          <joint name="R_Wrist1_Joint" class="upper" axis="1 0 0" range="-3.14159 3.14159"/>
                          <geom type="cylinder" size="0.02 0.03" pos="0 -0.046 0" rgba="0.22 0.23 0.25 1"/>
                          <body name="R_Wrist2_Link" pos="0 -0.046 0" quat="0 0 0.707106781 0.707106781">
                            <inertial pos="0.00063 -0.0636 0.00178" quat="0.5 0.5 -0.5 0.5" mass="0.1" diaginertia="0.00564673 0.00564673 0.00564673"/>
                            <joint name="R_Wrist2_Joint" class="upper" axis="0 -1 0" range="-2.094 2.094"/>
                            <geom type="box" size="0.03 0.03 0.01" pos="0 0 -0.025" rgba="0.22 0.23 0.25 1"/>
                            <geom type="box" size="0.03 0.03 0.01" pos="0 0 -0.025" rgba="0.22 0.23 0.25 1"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="L_HipYaw_Motor" joint="L_HipYaw_Joint"/>
    <motor name="L_HipRoll_Motor" joint="L_HipRoll_Joint"/>
    <motor name="L_HipPitch_Motor" joint="L_HipPitch_Joint"/>
    <motor name="L_Knee_Motor" joint="L_Knee_Joint"/>
    <motor name="L_AnklePitch_Motor" joint="L_AnklePitch_Joint"/>
    <motor name="L_AnkleRoll_Motor" joint="L_AnkleRoll_Joint"/>
    <motor name="R_HipYaw_Motor" joint="R_HipYaw_Joint"/>
    <motor name="R_HipRoll_Motor" joint="R_HipRoll_Joint"/>
    <motor name="R_HipPitch_Motor" joint="R_HipPitch_Joint"/>
    <motor name="R_Knee_Motor" joint="R_Knee_Joint"/>
    <motor name="R_AnklePitch_Motor" joint="R_AnklePitch_Joint"/>
    <motor name="R_AnkleRoll_Motor" joint="R_AnkleRoll_Joint"/>
    <motor name="Waist1_Motor" joint="Waist1_Joint"/>
    <motor name="Waist2_Motor" joint="Waist2_Joint"/>
    <motor name="Upperbody_Motor" joint="Upperbody_Joint"/>
    <motor name="L_Shoulder1_Motor" joint="L_Shoulder1_Joint"/>
    <motor name="L_Shoulder2_Motor" joint="L_Shoulder2_Joint"/>
    <motor name="L_Shoulder3_Motor" joint="L_Shoulder3_Joint"/>
    <motor name="L_Armlink_Motor" joint="L_Armlink_Joint"/>
    <motor name="L_Elbow_Motor" joint="L_Elbow_Joint"/>
    <motor name="L_Forearm_Motor" joint="L_Forearm_Joint"/>
    <motor name="L_Wrist1_Motor" joint="L_Wrist1_Joint"/>
    <motor name="L_Wrist2_Motor" joint="L_Wrist2_Joint"/>
    <motor name="Neck_Motor" joint="Neck_Joint"/>
    <motor name="Head_Motor" joint="Head_Joint"/>
    <motor name="R_Shoulder1_Motor" joint="R_Shoulder1_Joint"/>
    <motor name="R_Shoulder2_Motor" joint="R_Shoulder2_Joint"/>
    <motor name="R_Shoulder3_Motor" joint="R_Shoulder3_Joint"/>
    <motor name="R_Armlink_Motor" joint="R_Armlink_Joint"/>
    <motor name="R_Elbow_Motor" joint="R_Elbow_Joint"/>
    <motor name="R_Forearm_Motor" joint="R_Forearm_Joint"/>
    <motor name="R_Wrist1_Motor" joint="R_Wrist1_Joint"/>
    <motor name="R_Wrist2_Motor" joint="R_Wrist2_Joint"/>
  </actuator>

  <sensor>
    <force name="LF_Force" site="LF_FT"/>
    <torque name="LF_Torque" site="LF_FT"/>
    <force name="RF_Force" site="RF_FT"/>
    <torque name="RF_Torque" site="RF_FT"/>
    <accelerometer name="Pelvis_Acc" site="Pelvis_IMU"/>
    <gyro name="Pelvis_Gyro" site="Pelvis_IMU"/>
    <framequat name="Pelvis_Quat" objtype="site" objname="Pelvis_IMU"/>
  </sensor>

  <keyframe>
    <key name="front" qpos="0 0 0.92983 1 0 0 0 0 0 -0.24 0.6 -0.36 0 0 0 -0.24 0.6 -0.36 0 0 0 0 0.3 0.3 1.5 -1.27 -1 0 -1 0 0 0 -0.3 -0.3 -1.5 1.27 1 0 1 0"/>
  </keyframe>
</mujoco>
