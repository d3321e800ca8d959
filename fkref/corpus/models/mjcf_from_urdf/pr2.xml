<!-- pr2: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 pr2_description/pr2.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="pr2">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_footprint">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <body name="base_link" pos="0 0 0.051">
        <inertial pos="-0.061 0 0.293" quat="0.973598 0.00176356 -0.228065 -0.00944334" mass="116" diaginertia="6.29388 5.66925 3.04177"/>
        <body name="base_laser_link" pos="0.275 0 0.252">
          <inertial pos="0 0 0" quat="0.707107 0.707107 0 0" mass="0.001" diaginertia="0.0001 0.0001 1e-06"/>
        </body>
        <body name="fl_caster_rotation_link" pos="0.2246 0.2246 0.0282">
          <inertial pos="0 0 0.07" quat="0.589921 -0.182261 -0.205712 0.759247" mass="3.47308" diaginertia="0.0153925 0.0125446 0.0114568"/>
          <body name="fl_caster_l_wheel_link" pos="0 0.049 0">
            <inertial pos="0 0 0" quat="0.589921 -0.182261 -0.205712 0.759247" mass="0.44036" diaginertia="0.0153925 0.0125446 0.0114568"/>
          </body>
          <body name="fl_caster_r_wheel_link" pos="0 -0.049 0">
            <inertial pos="0 0 0" quat="0.589921 -0.182261 -0.205712 0.759247" mass="0.44036" diaginertia="0.0153925 0.0125446 0.0114568"/>
          </body>
        </body>
        <body name="fr_caster_rotation_link" pos="0.2246 -0.2246 0.0282">
          <inertial pos="0 0 0.07" quat="0.589921 -0.182261 -0.205712 0.759247" mass="3.47308" diaginertia="0.0153925 0.0125446 0.0114568"/>
          <body name="fr_caster_l_wheel_link" pos="0 0.049 0">
            <inertial pos="0 0 0" quat="0.589921 -0.182261 -0.205712 0.759247" mass="0.44036" diaginertia="0.0153925 0.0125446 0.0114568"/>
          </body>
          <body name="fr_caster_r_wheel_link" pos="0 -0.049 0">
            <inertial pos="0 0 0" quat="0.589921 -0.182261 -0.205712 0.759247" mass="0.44036" diaginertia="0.0153925 0.0125446 0.0114568"/>
          </body>
        </body>
        <body name="bl_caster_rotation_link" pos="-0.2246 0.2246 0.0282">
          <inertial pos="0 0 0.07" quat="0.589921 -0.182261 -0.205712 0.759247" mass="3.47308" diaginertia="0.0153925 0.0125446 0.0114568"/>
          <body name="bl_caster_l_wheel_link" pos="0 0.049 0">
            <inertial pos="0 0 0" quat="0.589921 -0.182261 -0.205712 0.759247" mass="0.44036" diaginertia="0.0153925 0.0125446 0.0114568"/>
          </body>
          <body name="bl_caster_r_wheel_link" pos="0 -0.049 0">
            <inertial pos="0 0 0" quat="0.589921 -0.182261 -0.205712 0.759247" mass="0.44036" diaginertia="0.0153925 0.0125446 0.0114568"/>
          </body>
        </body>
        <body name="br_caster_rotation_link" pos="-0.2246 -0.2246 0.0282">
          <inertial pos="0 0 0.07" quat="0.589921 -0.182261 -0.205712 0.759247" mass="3.47308" diaginertia="0.0153925 0.0125446 0.0114568"/>
          <body name="br_caster_l_wheel_link" pos="0 0.049 0">
            <inertial pos="0 0 0" quat="0.589921 -0.182261 -0.205712 0.759247" mass="0.44036" diaginertia="0.0153925 0.0125446 0.0114568"/>
          </body>
          <body name="br_caster_r_wheel_link" pos="0 -0.049 0">
            <inertial pos="0 0 0" quat="0.589921 -0.182261 -0.205712 0.759247" mass="0.44036" diaginertia="0.0153925 0.0125446 0.0114568"/>
          </body>
        </body>
        <body name="torso_lift_link" pos="-0.05 0 0.739675">
          <inertial pos="-0.1 0 -0.0885" quat="0.999335 0.00762631 0.0354529 0.00371175" mass="36.248" diaginertia="2.78307 2.51045 0.514581"/>
          <joint name="torso_lift_joint" type="slide" range="0 0.31" actuatorfrcrange="-10000 10000" damping="20000"/>
          <body name="imu_link" pos="-0.02977 -0.1497 0.164" quat="0 0 1 0">
            <inertial pos="0 0 0" quat="0.707107 0.707107 0 0" mass="0.001" diaginertia="0.0001 0.0001 1e-06"/>
          </body>
          <body name="head_pan_link" pos="-0.01707 0 0.38145">
            <inertial pos="-0.005717 0.010312 -0.029649" quat="-0.14527 0.703536 0.0770465 0.691373" mass="1.61112" diaginertia="0.00865153 0.00523378 0.00477857"/>
            <joint name="head_pan_joint" range="-3.007 3.007" actuatorfrcrange="-2.645 2.645" damping="1"/>
            <body name="head_tilt_link" pos="0.068 0 0">
              <inertial pos="0.041935 0.003569 0.028143" quat="0.538183 -0.126356 -0.109825 0.826034" mass="1.74973" diaginertia="0.0120282 0.0111449 0.00482039"/>
              <joint name="head_tilt_joint" range="-0.471238 1.39626" actuatorfrcrange="-15 15" damping="1" axis="0 1 0"/>
              <body name="head_plate_frame" pos="0.0232 0 0.0645">
                <inertial pos="0 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                <body name="sensor_mount_link">
                  <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.05" diaginertia="0.004 0.004 0.004"/>
                  <body name="high_def_frame" pos="0 -0.109 0.035">
                    <inertial pos="0 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                    <body name="high_def_optical_frame" quat="0.5 -0.5 0.5 -0.5">
                      <inertial pos="0 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                    </body>
                  </body>
                  <body name="double_stereo_link" pos="0 0 0.003">
                    <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.1" diaginertia="0.004 0.004 0.004"/>
                    <body name="wide_stereo_link" pos="0 0.03 0.0305">
                      <inertial pos="0 0 0" mass="0.1" diaginertia="0.01 0.01 0.01"/>
                      <body name="wide_stereo_optical_frame" quat="0.5 -0.5 0.5 -0.5"/>
                      <body name="wide_stereo_gazebo_l_stereo_camera_frame">
                        <inertial pos="0 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                        <body name="wide_stereo_gazebo_l_stereo_camera_optical_frame" quat="0.5 -0.5 0.5 -0.5"/>
                        <body name="wide_stereo_gazebo_r_stereo_camera_frame" pos="0 -0.09 0">
                          <inertial pos="0 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                          <body name="wide_stereo_gazebo_r_stereo_camera_optical_frame" quat="0.5 -0.5 0.5 -0.5"/>
                        </body>
                      </body>
                    </body>
                    <body name="narrow_stereo_link" pos="0 0.06 0.0305">
                      <inertial pos="0 0 0" mass="0.1" diaginertia="0.01 0.01 0.01"/>
                      <body name="narrow_stereo_optical_frame" quat="0.5 -0.5 0.5 -0.5"/>
                      <body name="narrow_stereo_gazebo_l_stereo_camera_frame">
                        <inertial pos="0 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                        <body name="narrow_stereo_gazebo_l_stereo_camera_optical_frame" quat="0.5 -0.5 0.5 -0.5"/>
                        <body name="narrow_stereo_gazebo_r_stereo_camera_frame" pos="0 -0.09 0">
                          <inertial pos="0 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                          <body name="narrow_stereo_gazebo_r_stereo_camera_optical_frame" quat="0.5 -0.5 0.5 -0.5"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
          <body name="laser_tilt_mount_link" pos="0.09893 0 0.227">
            <inertial pos="-0.03 0 -0.03" quat="0.707107 0.707107 0 0" mass="0.05" diaginertia="0.0001 0.0001 1e-05"/>
            <joint name="laser_tilt_mount_joint" range="-0.7854 1.48353" actuatorfrcrange="-0.65 0.65" damping="0.008" axis="0 1 0"/>
            <body name="laser_tilt_link" pos="0 0 0.03">
              <inertial pos="0 0 0" quat="0.707107 0.707107 0 0" mass="0.001" diaginertia="0.0001 0.0001 1e-06"/>
            </body>
          </body>
          <body name="r_shoulder_pan_link" pos="0 -0.188 0">
            <inertial pos="-0.001201 0.024513 -0.098231" quat="0.927482 -0.0876561 0.0740594 -0.355821" mass="25.7993" diaginertia="0.934201 0.837701 0.242033"/>
            <joint name="r_shoulder_pan_joint" range="-2.2854 0.714602" actuatorfrcrange="-30 30" damping="10"/>
            <body name="r_shoulder_lift_link" pos="0.1 0 0">
              <inertial pos="0.02195 -0.02664 -0.03127" quat="0.791779 0.478014 0.238984 0.295762" mass="2.74988" diaginertia="0.0261874 0.0207302 0.0151681"/>
              <joint name="r_shoulder_lift_joint" range="-0.5236 1.3963" actuatorfrcrange="-30 30" damping="10" axis="0 1 0"/>
              <body name="r_upper_arm_roll_link">
                <inertial pos="0 0 0" mass="0.1" diaginertia="0.01 0.01 0.01"/>
                <joint name="r_upper_arm_roll_joint" range="-3.9 0.8" actuatorfrcrange="-30 30" damping="0.1" axis="1 0 0"/>
                <body name="r_upper_arm_link">
                  <inertial pos="0.21398 -0.01621 -0.0002" quat="-0.0450196 0.697462 -0.088537 0.709705" mass="6.01769" diaginertia="0.0761385 0.0749307 0.0151327"/>
                  <body name="r_elbow_flex_link" pos="0.4 0 0">
                    <inertial pos="0.01014 0.00032 -0.01211" quat="0.308784 0.646797 0.639077 0.279084" mass="1.90327" diaginertia="0.00441852 0.00396477 0.00308977"/>
                    <joint name="r_elbow_flex_joint" range="-2.3213 0" actuatorfrcrange="-30 30" damping="1" axis="0 1 0"/>
                    <body name="r_forearm_roll_link">
                      <inertial pos="0 0 0" mass="0.1" diaginertia="0.01 0.01 0.01"/>
                      <joint name="r_forearm_roll_joint" actuatorfrcrange="-30 30" damping="0.1" axis="1 0 0" limited="false"/>
                      <body name="r_forearm_link">
                        <inertial pos="0.18791 -0.00017 -0.00912" quat="-0.000586585 0.726286 -0.0039687 0.687381" mass="2.57968" diaginertia="0.0166326 0.0150775 0.00360892"/>
                        <body name="r_wrist_flex_link" pos="0.321 0 0">
                          <inertial pos="-0.00157 0 -0.00075" quat="0.695976 0.696411 -0.12356 0.123942" mass="0.61402" diaginertia="0.000652771 0.000643391 0.000198244"/>
                          <joint name="r_wrist_flex_joint" range="-2.094 0" actuatorfrcrange="-10 10" damping="0.1" axis="0 1 0"/>
                          <body name="r_wrist_roll_link">
                            <inertial pos="0 0 0" mass="0.1" diaginertia="0.01 0.01 0.01"/>
                            <joint name="r_wrist_roll_joint" actuatorfrcrange="-10 10" damping="0.1" axis="1 0 0" limited="false"/>
                            <body name="r_gripper_palm_link">
                              <inertial pos="0.06623 0.00053 -0.00119" quat="-0.0181842 0.706274 0.0160771 0.707523" mass="0.58007" diaginertia="0.000865637 0.000678178 0.000351471"/>
                              <body name="r_gripper_led_frame" pos="0.0513 0 0.0244"/>
                              <body name="r_gripper_motor_accelerometer_link">
                                <inertial pos="0 0 0" mass="0.001" diaginertia="0.001 0.001 0.001"/>
                              </body>
                              <body name="r_gripper_tool_frame" pos="0.18 0 0"/>
                              <body name="r_gripper_l_finger_link" pos="0.07691 0.01 0">
                                <inertial pos="0.03598 0.0173 -0.00164" quat="0.57444 0.429111 0.518782 0.465562" mass="0.17126" diaginertia="0.00019774 0.000181336 7.66239e-05"/>
                                <joint name="r_gripper_l_finger_joint" range="0 0.548" actuatorfrcrange="-1000 1000" damping="0.2"/>
                                <body name="r_gripper_l_finger_tip_link" pos="0.09137 0.00495 0">
                                  <inertial pos="0.00423 0.00284 0" quat="0.249588 0.661594 -0.249588 0.661594" mass="0.04419" diaginertia="1.54177e-05 1.50049e-05 3.23624e-06"/>
                                  <joint name="r_gripper_l_finger_tip_joint" range="0 0.548" actuatorfrcrange="-1000 1000" damping="0.01" axis="0 0 -1"/>
                                </body>
                              </body>
                              <body name="r_gripper_r_finger_link" pos="0.07691 -0.01 0">
                                <inertial pos="0.03576 -0.01736 -0.00095" quat="0.474684 0.510909 0.446353 0.560727" mass="0.17389" diaginertia="0.000198903 0.00018134 7.66847e-05"/>
                                <joint name="r_gripper_r_finger_joint" range="0 0.548" actuatorfrcrange="-1000 1000" damping="0.2" axis="0 0 -1"/>
                                <body name="r_gripper_r_finger_tip_link" pos="0.09137 -0.00495 0">
                                  <inertial pos="0.00423 -0.00284 0" quat="-0.249588 0.661594 0.249588 0.661594" mass="0.04419" diaginertia="1.54177e-05 1.50049e-05 3.23624e-06"/>
                                  <joint name="r_gripper_r_finger_tip_joint" range="0 0.548" actuatorfrcrange="-1000 1000" damping="0.01"/>
                                  <body name="r_gripper_l_finger_tip_frame"/>
                                </body>
                              </body>
                              <body name="r_gripper_l_parallel_link" pos="0.05891 0.031 0">
                                <inertial pos="0.03598 0.0173 -0.00164" quat="0.57444 0.429111 0.518782 0.465562" mass="0.17126" diaginertia="0.00019774 0.000181336 7.66239e-05"/>
                                <joint name="r_gripper_l_parallel_root_joint" range="0 0.548" actuatorfrcrange="-1000 1000" damping="0.2"/>
                              </body>
                              <body name="r_gripper_r_parallel_link" pos="0.05891 -0.031 0">
                                <inertial pos="0.03576 -0.01736 -0.00095" quat="0.474684 0.510909 0.446353 0.560727" mass="0.17389" diaginertia="0.000198903 0.00018134 7.66847e-05"/>
                                <joint name="r_gripper_r_parallel_root_joint" range="0 0.548" actuatorfrcrange="-1000 1000" damping="0.2" axis="0 0 -1"/>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                      <body name="r_forearm_cam_frame" pos="0.135 0 0.044" quat="0.679288 0.679288 -0.196387 0.196387">
                        <inertial pos="0 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                        <body name="r_forearm_cam_optical_frame" quat="0.5 -0.5 0.5 -0.5"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
          <body name="l_shoulder_pan_link" pos="0 0.188 0">
            <inertial pos="-0.001201 0.024513 -0.098231" quat="0.927482 -0.0876561 0.0740594 -0.355821" mass="25.7993" diaginertia="0.934201 0.837701 0.242033"/>
            <joint name="l_shoulder_pan_joint" range="-0.714602 2.2854" actuatorfrcrange="-30 30" damping="10"/>
            <body name="l_shoulder_lift_link" pos="0.1 0 0">
              <inertial pos="0.02195 -0.02664 -0.03127" quat="0.791779 0.478014 0.238984 0.295762" mass="2.74988" diaginertia="0.0261874 0.0207302 0.0151681"/>
              <joint name="l_shoulder_lift_joint" range="-0.5236 1.3963" actuatorfrcrange="-30 30" damping="10" axis="0 1 0"/>
              <body name="l_upper_arm_roll_link">
                <inertial pos="0 0 0" mass="0.1" diaginertia="0.01 0.01 0.01"/>
                <joint name="l_upper_arm_roll_joint" range="-0.8 3.9" actuatorfrcrange="-30 30" damping="0.1" axis="1 0 0"/>
                <body name="l_upper_arm_link">
                  <inertial pos="0.21405 0.01658 -0.00057" quat="-0.0909011 0.708675 -0.0516381 0.697746" mass="6.01769" diaginertia="0.0760697 0.0748821 0.0151071"/>
                  <body name="l_elbow_flex_link" pos="0.4 0 0">
                    <inertial pos="0.01014 0.00032 -0.01211" quat="0.308784 0.646797 0.639077 0.279084" mass="1.90327" diaginertia="0.00441852 0.00396477 0.00308977"/>
                    <joint name="l_elbow_flex_joint" range="-2.3213 0" actuatorfrcrange="-30 30" damping="1" axis="0 1 0"/>
                    <body name="l_forearm_roll_link">
                      <inertial pos="0 0 0" mass="0.1" diaginertia="0.01 0.01 0.01"/>
                      <joint name="l_forearm_roll_joint" actuatorfrcrange="-30 30" damping="0.1" axis="1 0 0" limited="false"/>
                      <body name="l_forearm_link">
                        <inertial pos="0.18791 -0.00017 -0.00912" quat="-0.000586585 0.726286 -0.0039687 0.687381" mass="2.57968" diaginertia="0.0166326 0.0150775 0.00360892"/>
                        <body name="l_wrist_flex_link" pos="0.321 0 0">
                          <inertial pos="-0.00157 0 -0.00075" quat="0.695976 0.696411 -0.12356 0.123942" mass="0.61402" diaginertia="0.000652771 0.000643391 0.000198244"/>
                          <joint name="l_wrist_flex_joint" range="-2.094 0" actuatorfrcrange="-10 10" damping="0.1" axis="0 1 0"/>
                          <body name="l_wrist_roll_link">
                            <inertial pos="0 0 0" mass="0.1" diaginertia="0.01 0.01 0.01"/>
                            <joint name="l_wrist_roll_joint" actuatorfrcrange="-10 10" damping="0.1" axis="1 0 0" limited="false"/>
                            <body name="l_gripper_palm_link">
                              <inertial pos="0.06623 0.00053 -0.00119" quat="-0.0181842 0.706274 0.0160771 0.707523" mass="0.58007" diaginertia="0.000865637 0.000678178 0.000351471"/>
                              <body name="l_gripper_led_frame" pos="0.0513 0 0.0244"/>
                              <body name="l_gripper_motor_accelerometer_link">
                                <inertial pos="0 0 0" mass="0.001" diaginertia="0.001 0.001 0.001"/>
                              </body>
                              <body name="l_gripper_tool_frame" pos="0.18 0 0"/>
                              <body name="l_gripper_l_finger_link" pos="0.07691 0.01 0">
                                <inertial pos="0.03598 0.0173 -0.00164" quat="0.57444 0.429111 0.518782 0.465562" mass="0.17126" diaginertia="0.00019774 0.000181336 7.66239e-05"/>
                                <joint name="l_gripper_l_finger_joint" range="0 0.548" actuatorfrcrange="-1000 1000" damping="0.2"/>
                                <body name="l_gripper_l_finger_tip_link" pos="0.09137 0.00495 0">
                                  <inertial pos="0.00423 0.00284 0" quat="0.249588 0.661594 -0.249588 0.661594" mass="0.04419" diaginertia="1.54177e-05 1.50049e-05 3.23624e-06"/>
                                  <joint name="l_gripper_l_finger_tip_joint" range="0 0.548" actuatorfrcrange="-1000 1000" damping="0.01" axis="0 0 -1"/>
                                </body>
                              </body>
                              <body name="l_gripper_r_finger_link" pos="0.07691 -0.01 0">
                                <inertial pos="0.03576 -0.01736 -0.00095" quat="0.474684 0.510909 0.446353 0.560727" mass="0.17389" diaginertia="0.000198903 0.00018134 7.66847e-05"/>
                                <joint name="l_gripper_r_finger_joint" range="0 0.548" actuatorfrcrange="-1000 1000" damping="0.2" axis="0 0 -1"/>
                                <body name="l_gripper_r_finger_tip_link" pos="0.09137 -0.00495 0">
                                  <inertial pos="0.00423 -0.00284 0" quat="-0.249588 0.661594 0.249588 0.661594" mass="0.04419" diaginertia="1.54177e-05 1.50049e-05 3.23624e-06"/>
                                  <joint name="l_gripper_r_finger_tip_joint" range="0 0.548" actuatorfrcrange="-1000 1000" damping="0.01"/>
                                  <body name="l_gripper_l_finger_tip_frame"/>
                                </body>
                              </body>
                              <body name="l_gripper_l_parallel_link" pos="0.05891 0.031 0">
                                <inertial pos="0.03598 0.0173 -0.00164" quat="0.57444 0.429111 0.518782 0.465562" mass="0.17126" diaginertia="0.00019774 0.000181336 7.66239e-05"/>
                                <joint name="l_gripper_l_parallel_root_joint" range="0 0.548" actuatorfrcrange="-1000 1000" damping="0.2"/>
                              </body>
                              <body name="l_gripper_r_parallel_link" pos="0.05891 -0.031 0">
                                <inertial pos="0.03576 -0.01736 -0.00095" quat="0.474684 0.510909 0.446353 0.560727" mass="0.17389" diaginertia="0.000198903 0.00018134 7.66847e-05"/>
                                <joint name="l_gripper_r_parallel_root_joint" range="0 0.548" actuatorfrcrange="-1000 1000" damping="0.2" axis="0 0 -1"/>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                      <body name="l_forearm_cam_frame" pos="0.135 0 0.044" quat="0.679288 -0.679288 -0.196387 -0.196387">
                        <inertial pos="0 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                        <body name="l_forearm_cam_optical_frame" quat="0.5 -0.5 0.5 -0.5"/>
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

  <equality>
    <joint joint1="r_gripper_r_finger_joint" joint2="r_gripper_l_finger_joint"/>
    <joint joint1="r_gripper_l_parallel_root_joint" joint2="r_gripper_l_finger_joint"/>
    <joint joint1="r_gripper_r_parallel_root_joint" joint2="r_gripper_l_finger_joint" polycoef="0 -1 0 0 0"/>
    <joint joint1="r_gripper_l_finger_tip_joint" joint2="r_gripper_l_finger_joint"/>
    <joint joint1="r_gripper_r_finger_tip_joint" joint2="r_gripper_l_finger_joint"/>
    <joint joint1="l_gripper_r_finger_joint" joint2="l_gripper_l_finger_joint"/>
    <joint joint1="l_gripper_l_parallel_root_joint" joint2="l_gripper_l_finger_joint"/>
    <joint joint1="l_gripper_r_parallel_root_joint" joint2="l_gripper_l_finger_joint" polycoef="0 -1 0 0 0"/>
    <joint joint1="l_gripper_l_finger_tip_joint" joint2="l_gripper_l_finger_joint"/>
    <joint joint1="l_gripper_r_finger_tip_joint" joint2="l_gripper_l_finger_joint"/>
  </equality>
</mujoco>
