<!-- baxter: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 baxter_description/baxter.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="baxter">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base">
      <body name="collision_head_link_1" pos="0.11 0 0.75">
        <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
      </body>
      <body name="collision_head_link_2" pos="0.11 0 0.75">
        <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
      </body>
      <body name="torso">
        <inertial pos="0 0 0" quat="0.997433 0.00167179 0.0715546 -0.00209003" mass="35.3365" diaginertia="1.87139 1.66268 0.779991"/>
        <body name="left_torso_itb" pos="-0.08897 0.15593 0.389125" quat="3.2758e-05 -3.2758e-05 0.707107 0.707107">
          <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
        </body>
        <body name="right_torso_itb" pos="-0.08897 -0.15593 0.389125" quat="0.707107 0.707107 0 0">
          <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
        </body>
        <body name="head" pos="0.06 0 0.686">
          <inertial pos="0 0 0" quat="0.339345 0.850736 -0.347392 0.201027" mass="0.547767" diaginertia="0.00474065 0.00461087 0.00199949"/>
          <joint name="head_pan" range="-1.3963 1.3963" actuatorfrcrange="-50000 50000" damping="0.7"/>
          <body name="dummyhead1">
            <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
          </body>
          <body name="screen" pos="0.1227 0 0" quat="0.453099 0.542864 0.542864 0.453099">
            <inertial pos="0 0 0" quat="0.995785 0.0113499 -0.000390869 0.0910132" mass="0.440171" diaginertia="0.0040484 0.00275826 0.00150834"/>
            <body name="display" pos="0 -0.016 0">
              <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
            </body>
          </body>
          <body name="head_camera_link" pos="0.12839 0 0.06368" quat="0.453099 0.542864 0.542864 0.453099">
            <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
          </body>
        </body>
        <body name="sonar_ring" pos="0.0947 0 0.817">
          <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
        </body>
        <body name="right_arm_mount" pos="0.024645 -0.219645 0.118588" quat="0.923879 0 0 -0.382684">
          <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
          <body name="right_upper_shoulder" pos="0.055695 0 0.011038">
            <inertial pos="0.01783 0.00086 0.19127" quat="0.975667 0.0673304 -0.206117 0.032517" mass="5.70044" diaginertia="0.0498344 0.0377511 0.0331351"/>
            <joint name="right_s0" range="-1.70168 1.70168" actuatorfrcrange="-50 50" damping="0.7"/>
            <body name="right_lower_shoulder" pos="0.069 0 0.27035" quat="0.707107 -0.707107 0 0">
              <inertial pos="0.06845 0.00269 -0.00529" quat="0.447487 0.536948 0.56425 0.439391" mass="3.22698" diaginertia="0.0278991 0.0212327 0.0112937"/>
              <joint name="right_s1" range="-2.147 1.047" actuatorfrcrange="-50 50" damping="0.7"/>
              <body name="right_upper_elbow" pos="0.102 0 0" quat="0.5 0.5 0.5 0.5">
                <inertial pos="-0.00276 0.00132 0.18086" quat="0.838995 -0.0423128 -0.121287 0.52876" mass="4.31272" diaginertia="0.0287695 0.0273625 0.011409"/>
                <joint name="right_e0" range="-3.05418 3.05418" actuatorfrcrange="-50 50" damping="0.7"/>
                <body name="right_lower_elbow" pos="0.069 0 0.26242" quat="0.5 -0.5 -0.5 -0.5">
                  <inertial pos="0.02611 0.00159 -0.01117" quat="0.440433 0.577149 0.562777 0.395221" mass="2.07206" diaginertia="0.0132096 0.00950002 0.00685697"/>
                  <joint name="right_e1" range="-0.05 2.618" actuatorfrcrange="-50 50" damping="0.7"/>
                  <body name="right_upper_forearm" pos="0.10359 0 0" quat="0.5 0.5 0.5 0.5">
                    <inertial pos="-0.00168 0.0046 0.13952" quat="0.892709 -0.0256256 0.00446985 0.449882" mass="2.24665" diaginertia="0.016916 0.0165511 0.00371123"/>
                    <joint name="right_w0" range="-3.059 3.059" actuatorfrcrange="-15 15" damping="0.7"/>
                    <body name="right_arm_itb" pos="-0.0565 0 0.12" quat="0.5 -0.5 -0.5 0.5">
                      <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
                    </body>
                    <body name="right_lower_forearm" pos="0.01 0 0.2707" quat="0.5 -0.5 -0.5 -0.5">
                      <inertial pos="0.06041 0.00697 0.006" quat="0.456911 0.468526 0.475683 0.587743" mass="1.60979" diaginertia="0.00708828 0.00552689 0.00379383"/>
                      <joint name="right_w1" range="-1.5708 2.094" actuatorfrcrange="-15 15" damping="0.7"/>
                      <body name="right_wrist" pos="0.115975 0 0" quat="0.5 0.5 0.5 0.5">
                        <inertial pos="0.00198 0.00125 0.01855" quat="0.0594844 0.68926 -0.16016 0.704082" mass="0.35093" diaginertia="0.0003082 0.000269928 0.000251035"/>
                        <joint name="right_w2" range="-3.059 3.059" actuatorfrcrange="-15 15" damping="0.7"/>
                        <body name="right_hand_link" pos="0 0 0.11355">
                          <inertial pos="0.01093 0.00042 -0.01532" quat="0.025365 0.814618 0.0196357 0.579109" mass="0.19125" diaginertia="0.000246058 0.000211549 0.000167391"/>
                          <body name="right_hand_camera_link" pos="0.03825 0.012 0.015355" quat="0.707107 0 0 -0.707107">
                            <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
                          </body>
                          <body name="right_hand_camera_axis_link" pos="0.03825 0.012 0.015355">
                            <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
                          </body>
                          <body name="right_hand_range_link" pos="0.032 -0.020245 0.0288" quat="0.5 -0.5 -0.5 -0.5">
                            <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
                          </body>
                          <body name="right_hand_accelerometer_link" pos="0.00198 0.000133 -0.0146">
                            <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
                          </body>
                          <body name="right_gripper_base_link" pos="0 0 0.025">
                            <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.3" diaginertia="3e-08 2e-08 2e-08"/>
                            <body name="right_gripper" pos="0 0 0.1327">
                              <inertial pos="0 0 0" mass="0.0001" diaginertia="0 0 0"/>
                            </body>
                            <body name="r_gripper_l_finger" pos="0 -0.0015 0.02">
                              <inertial pos="0 0 0" mass="0.02" diaginertia="0.01 0.01 0.01"/>
                              <joint name="r_gripper_l_finger_joint" type="slide" range="0 0.020833" actuatorfrcrange="-20 20" damping="0.7" axis="0 1 0"/>
                              <body name="r_gripper_l_finger_tip" pos="0 0.01725 0.1127">
                                <inertial pos="0 0 0" mass="0.01" diaginertia="0.01 0.01 0.01"/>
                              </body>
                            </body>
                            <body name="r_gripper_r_finger" pos="0 0.0015 0.02">
                              <inertial pos="0 0 0" mass="0.02" diaginertia="0.01 0.01 0.01"/>
                              <joint name="r_gripper_r_finger_joint" type="slide" range="-0.020833 0" actuatorfrcrange="-20 20" damping="0.7" axis="0 1 0"/>
                              <body name="r_gripper_r_finger_tip" pos="0 -0.01725 0.1127">
                                <inertial pos="0 0 0" mass="0.01" diaginertia="0.01 0.01 0.01"/>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                  <body name="right_upper_forearm_visual" pos="0.088 0 0" quat="0.5 0.5 0.5 0.5">
                    <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
                  </body>
                </body>
              </body>
              <body name="right_upper_elbow_visual" pos="0.107 0 0" quat="0.5 0.5 0.5 0.5">
                <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
              </body>
            </body>
          </body>
        </body>
        <body name="left_arm_mount" pos="0.024645 0.219645 0.118588" quat="0.923879 0 0 0.382684">
          <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
          <body name="left_upper_shoulder" pos="0.055695 0 0.011038">
            <inertial pos="0.01783 0.00086 0.19127" quat="0.975667 0.0673304 -0.206117 0.032517" mass="5.70044" diaginertia="0.0498344 0.0377511 0.0331351"/>
            <joint name="left_s0" range="-1.70168 1.70168" actuatorfrcrange="-50 50" damping="0.7"/>
            <body name="left_lower_shoulder" pos="0.069 0 0.27035" quat="0.707107 -0.707107 0 0">
              <inertial pos="0.06845 0.00269 -0.00529" quat="0.447487 0.536948 0.56425 0.439391" mass="3.22698" diaginertia="0.0278991 0.0212327 0.0112937"/>
              <joint name="left_s1" range="-2.147 1.047" actuatorfrcrange="-50 50" damping="0.7"/>
              <body name="left_upper_elbow" pos="0.102 0 0" quat="0.5 0.5 0.5 0.5">
                <inertial pos="-0.00276 0.00132 0.18086" quat="0.838995 -0.0423128 -0.121287 0.52876" mass="4.31272" diaginertia="0.0287695 0.0273625 0.011409"/>
                <joint name="left_e0" range="-3.05418 3.05418" actuatorfrcrange="-50 50" damping="0.7"/>
                <body name="left_lower_elbow" pos="0.069 0 0.26242" quat="0.5 -0.5 -0.5 -0.5">
                  <inertial pos="0.02611 0.00159 -0.01117" quat="0.440433 0.577149 0.562777 0.395221" mass="2.07206" diaginertia="0.0132096 0.00950002 0.00685697"/>
                  <joint name="left_e1" range="-0.05 2.618" actuatorfrcrange="-50 50" damping="0.7"/>
                  <body name="left_upper_forearm" pos="0.10359 0 0" quat="0.5 0.5 0.5 0.5">
                    <inertial pos="-0.00168 0.0046 0.13952" quat="0.892709 -0.0256256 0.00446985 0.449882" mass="2.24665" diaginertia="0.016916 0.0165511 0.00371123"/>
                    <joint name="left_w0" range="-3.059 3.059" actuatorfrcrange="-15 15" damping="0.7"/>
                    <body name="left_arm_itb" pos="-0.0565 0 0.12" quat="0.5 -0.5 -0.5 0.5">
                      <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
                    </body>
                    <body name="left_lower_forearm" pos="0.01 0 0.2707" quat="0.5 -0.5 -0.5 -0.5">
                      <inertial pos="0.06041 0.00697 0.006" quat="0.456911 0.468526 0.475683 0.587743" mass="1.60979" diaginertia="0.00708828 0.00552689 0.00379383"/>
                      <joint name="left_w1" range="-1.5708 2.094" actuatorfrcrange="-15 15" damping="0.7"/>
                      <body name="left_wrist" pos="0.115975 0 0" quat="0.5 0.5 0.5 0.5">
                        <inertial pos="0.00198 0.00125 0.01855" quat="0.0594844 0.68926 -0.16016 0.704082" mass="0.35093" diaginertia="0.0003082 0.000269928 0.000251035"/>
                        <joint name="left_w2" range="-3.059 3.059" actuatorfrcrange="-15 15" damping="0.7"/>
                        <body name="left_hand_link" pos="0 0 0.11355">
                          <inertial pos="0.01093 0.00042 -0.01532" quat="0.025365 0.814618 0.0196357 0.579109" mass="0.19125" diaginertia="0.000246058 0.000211549 0.000167391"/>
                          <body name="left_hand_camera_link" pos="0.03825 0.012 0.015355" quat="0.707107 0 0 -0.707107">
                            <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
                          </body>
                          <body name="left_hand_camera_axis_link" pos="0.03825 0.012 0.015355">
                            <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
                          </body>
                          <body name="left_hand_range_link" pos="0.032 -0.020245 0.0288" quat="0.5 -0.5 -0.5 -0.5">
                            <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
                          </body>
                          <body name="left_hand_accelerometer_link" pos="0.00198 0.000133 -0.0146">
                            <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
                          </body>
                          <body name="left_gripper_base_link" pos="0 0 0.025">
                            <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.3" diaginertia="3e-08 2e-08 2e-08"/>
                            <body name="left_gripper" pos="0 0 0.1327">
                              <inertial pos="0 0 0" mass="0.0001" diaginertia="0 0 0"/>
                            </body>
                            <body name="l_gripper_l_finger" pos="0 -0.0015 0.02">
                              <inertial pos="0 0 0" mass="0.02" diaginertia="0.01 0.01 0.01"/>
                              <joint name="l_gripper_l_finger_joint" type="slide" range="0 0.020833" actuatorfrcrange="-20 20" damping="0.7" axis="0 1 0"/>
                              <body name="l_gripper_l_finger_tip" pos="0 0.01725 0.1127">
                                <inertial pos="0 0 0" mass="0.01" diaginertia="0.01 0.01 0.01"/>
                              </body>
                            </body>
                            <body name="l_gripper_r_finger" pos="0 0.0015 0.02">
                              <inertial pos="0 0 0" mass="0.02" diaginertia="0.01 0.01 0.01"/>
                              <joint name="l_gripper_r_finger_joint" type="slide" range="-0.020833 0" actuatorfrcrange="-20 20" damping="0.7" axis="0 1 0"/>
                              <body name="l_gripper_r_finger_tip" pos="0 -0.01725 0.1127">
                                <inertial pos="0 0 0" mass="0.01" diaginertia="0.01 0.01 0.01"/>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                  <body name="left_upper_forearm_visual" pos="0.088 0 0" quat="0.5 0.5 0.5 0.5">
                    <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
                  </body>
                </body>
              </body>
              <body name="left_upper_elbow_visual" pos="0.107 0 0" quat="0.5 0.5 0.5 0.5">
                <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
              </body>
            </body>
          </body>
        </body>
        <body name="pedestal">
          <inertial pos="0 0 0" quat="0.659267 -0.259505 -0.260945 0.655692" mass="60.864" diaginertia="6.0869 5.81635 4.20915"/>
        </body>
      </body>
    </body>
  </worldbody>

  <equality>
    <joint joint1="l_gripper_r_finger_joint" joint2="l_gripper_l_finger_joint" polycoef="0 -1 0 0 0"/>
    <joint joint1="r_gripper_r_finger_joint" joint2="r_gripper_l_finger_joint" polycoef="0 -1 0 0 0"/>
  </equality>
</mujoco>
