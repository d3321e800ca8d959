<!-- tiago_pro: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 tiago_pro_description/tiago_pro.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="tiago_pro">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_footprint">
      <body name="base_link" pos="0 0 0.0762">
        <inertial pos="0.0026742 0.00027459 0.086363" quat="0.00180365 0.707337 -0.00172269 0.706872" mass="34.047" diaginertia="0.46036 0.299912 0.227768"/>
        <body name="base_rear_laser_link" pos="-0.27512 0.18297 0.13244" quat="0 -0.382683 -0.92388 0">
          <inertial pos="-0.02559 -0.00056 -0.05732" quat="0.0095297 0.665995 -0.011891 0.7458" mass="0.28922" diaginertia="5.87436e-05 3.37527e-05 2.58643e-05"/>
        </body>
        <body name="base_front_laser_link" pos="0.27512 -0.18297 0.13244" quat="0 -0.92388 0.382683 0">
          <inertial pos="-0.02559 -0.00056 -0.05732" quat="0.0095297 0.665995 -0.011891 0.7458" mass="0.28922" diaginertia="5.87436e-05 3.37527e-05 2.58643e-05"/>
        </body>
        <body name="virtual_base_laser_link" pos="0 0 0.13244"/>
        <body name="base_imu_link" pos="-0.287 0 0.092163" quat="0.707107 0 0 0.707107"/>
        <body name="base_dock_link" pos="0.3535 0 0.0596">
          <inertial pos="-0.0037082 0 0" mass="0.032242" diaginertia="2.1302e-05 1.2058e-05 1.0058e-05"/>
        </body>
        <body name="base_antenna_right_link" pos="-0.2015 -0.13 0.2165">
          <inertial pos="0.027807 -0.0085125 0.015138" quat="0.567056 0.569916 0.421558 0.419442" mass="0.02311" diaginertia="1.89426e-05 1.85425e-05 7.51656e-07"/>
        </body>
        <body name="base_antenna_left_link" pos="-0.2015 0.13 0.2165">
          <inertial pos="0.027807 0.0085125 0.015138" quat="0.419442 0.421558 0.569916 0.567056" mass="0.02311" diaginertia="1.89426e-05 1.85425e-05 7.51656e-07"/>
        </body>
        <body name="suspension_front_right_link" pos="0.244 -0.1725 0" quat="0.707107 0 0 -0.707107">
          <inertial pos="-0.058182 -0.0043908 -0.0057695" quat="0.669438 0.682778 -0.250254 0.151788" mass="1.2879" diaginertia="0.00162807 0.00157328 0.000581032"/>
          <body name="wheel_front_right_link" pos="0.050675 0 0" quat="0.5 -0.5 -0.5 0.5">
            <inertial pos="5.4922e-09 6.9775e-05 0.011144" quat="-0.00155741 0.707105 -0.00155919 0.707105" mass="0.70767" diaginertia="0.000401311 0.000355289 0.00035492"/>
            <joint name="wheel_front_right_joint" actuatorfrcrange="-6 6" damping="1" frictionloss="2" limited="false"/>
          </body>
        </body>
        <body name="suspension_front_left_link" pos="0.244 0.1725 0" quat="0.707107 0 0 0.707107">
          <inertial pos="-0.058182 0.0043908 -0.0057695" quat="0.682778 0.669438 -0.151788 0.250254" mass="1.2879" diaginertia="0.00162807 0.00157328 0.000581032"/>
          <body name="wheel_front_left_link" pos="0.050675 0 0" quat="0.5 -0.5 0.5 -0.5">
            <inertial pos="5.4922e-09 -6.9775e-05 -0.011144" quat="-0.00155741 0.707105 -0.00155919 0.707105" mass="0.70767" diaginertia="0.000401311 0.000355289 0.00035492"/>
            <joint name="wheel_front_left_joint" actuatorfrcrange="-6 6" damping="1" frictionloss="2" limited="false"/>
          </body>
        </body>
        <body name="suspension_rear_right_link" pos="-0.244 -0.1725 0" quat="0.707107 0 0 -0.707107">
          <inertial pos="-0.058182 0.0043908 -0.0057695" quat="0.682778 0.669438 -0.151788 0.250254" mass="1.2879" diaginertia="0.00162807 0.00157328 0.000581032"/>
          <body name="wheel_rear_right_link" pos="0.050675 0 0" quat="0.5 -0.5 -0.5 0.5">
            <inertial pos="-5.4922e-09 -6.9775e-05 0.011144" quat="0.00155741 0.707105 0.00155919 0.707105" mass="0.70767" diaginertia="0.000401311 0.000355289 0.00035492"/>
            <joint name="wheel_rear_right_joint" actuatorfrcrange="-6 6" damping="1" frictionloss="2" limited="false"/>
          </body>
        </body>
        <body name="suspension_rear_left_link" pos="-0.244 0.1725 0" quat="0.707107 0 0 0.707107">
          <inertial pos="-0.058182 -0.0043908 -0.0057695" quat="0.669438 0.682778 -0.250254 0.151788" mass="1.2879" diaginertia="0.00162807 0.00157328 0.000581032"/>
          <body name="wheel_rear_left_link" pos="0.050675 0 0" quat="0.5 -0.5 0.5 -0.5">
            <inertial pos="-5.4922e-09 6.9775e-05 -0.011144" quat="0.00155741 0.707105 0.00155919 0.707105" mass="0.70767" diaginertia="0.000401311 0.000355289 0.00035492"/>
            <joint name="wheel_rear_left_joint" actuatorfrcrange="-6 6" damping="1" frictionloss="2" limited="false"/>
          </body>
        </body>
        <body name="torso_base_link" pos="-0.0245 0 0.215">
          <inertial pos="-0.0436245 -5.47055e-05 0.0277533" quat="0.0346063 0.680138 -0.0364033 0.731361" mass="1.00223" diaginertia="0.0122314 0.00691147 0.00657295"/>
          <body name="torso_lift_link" pos="0 0 0.5545">
            <inertial pos="0 0 0" quat="0.704705 0.705193 0.0551907 -0.0552006" mass="3.24266" diaginertia="0.0295505 0.0289921 0.0170989"/>
            <joint name="torso_lift_joint" type="slide" range="0 0.35" actuatorfrcrange="-2000 2000" damping="1000"/>
            <body name="torso_head_link" pos="0 0 0.04">
              <inertial pos="0 0 -0.00811522" quat="0 0.707107 0 0.707107" mass="0.19542" diaginertia="0.000881921 0.000498457 0.00043918"/>
              <body name="head_1_link">
                <inertial pos="-0.0037459 -4.6685e-05 0.1055" quat="0.989566 0.0092377 0.143783 -0.00100727" mass="0.15566" diaginertia="0.00053891 0.000350222 0.000315288"/>
                <joint name="head_1_joint" range="-1.309 1.309" actuatorfrcrange="-5.197 5.197" damping="0.5" frictionloss="1"/>
                <body name="head_2_link" pos="0.0425 0 0.10585" quat="0.707107 0.707107 0 0">
                  <inertial pos="-0.00875103 0.114127 -0.000389071" quat="0.696254 0.693868 0.130789 -0.129121" mass="0.846359" diaginertia="0.00645168 0.00481889 0.00249807"/>
                  <joint name="head_2_joint" range="-1.0472 0.34907" actuatorfrcrange="-2.77 2.77" damping="0.5" frictionloss="1"/>
                  <body name="sellion_link" pos="0.04 0.09205 0" quat="0.707107 -0.707107 0 0"/>
                  <body name="head_front_camera_bottom_screw_frame" pos="0.0416 0.1555 0" quat="0.707105 -0.707108 0 0">
                    <body name="head_front_camera_link" pos="0.0106 0.0175 0.0125">
                      <inertial pos="0.0019 -0.01244 0.00025" quat="0.707107 0.707107 0 0" mass="0.075" diaginertia="5e-05 5e-05 1e-05"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
            <body name="torso_arm_left_link" pos="0.0898413 0.159181 -0.0920547" quat="0.418942 -0.703916 0.492887 -0.293346"/>
            <body name="torso_arm_right_link" pos="0.0898413 -0.159181 -0.0920547" quat="0.293346 -0.492887 0.703916 -0.418942"/>
            <body name="arm_left_1_link" pos="0.08976 0.15918 -0.092008" quat="0.418942 -0.703926 0.492878 -0.293337">
              <inertial pos="0.0043916 0.016184 0.15576" quat="0.995877 -0.0736287 -0.0165883 0.0503317" mass="1.1325" diaginertia="0.00255401 0.00238017 0.000938535"/>
              <joint name="arm_left_1_joint" range="-0.523599 4.71239" actuatorfrcrange="-43 43" damping="1" frictionloss="1"/>
              <body name="arm_left_2_link" pos="0.03711 0.02 0.18" quat="0.5 -0.5 0.5 -0.5">
                <inertial pos="0.01786 -0.11956 -0.032097" quat="0.372627 0.555033 -0.540311 0.51103" mass="1.0436" diaginertia="0.00163669 0.00151951 0.000828169"/>
                <joint name="arm_left_2_joint" range="-2.44346 1.13446" actuatorfrcrange="-43 43" damping="1" frictionloss="1"/>
                <body name="arm_left_3_link" pos="0.02 -0.17011 -0.03711" quat="0.707107 0.707107 0 0">
                  <inertial pos="0.016184 -0.0043916 0.13565" quat="0.668601 0.0403337 0.063793 0.739781" mass="1.1325" diaginertia="0.00255401 0.00238017 0.000938535"/>
                  <joint name="arm_left_3_joint" range="-2.61799 2.61799" actuatorfrcrange="-26 26" damping="1" frictionloss="1"/>
                  <body name="arm_left_4_link" pos="0.02 -0.03711 0.15989" quat="0.707107 0.707107 0 0">
                    <inertial pos="-0.01786 0.11956 -0.032097" quat="0.540311 0.51103 -0.372627 0.555033" mass="1.0436" diaginertia="0.00163669 0.00151951 0.000828169"/>
                    <joint name="arm_left_4_joint" range="-2.44346 1.13446" actuatorfrcrange="-26 26" damping="1" frictionloss="1"/>
                    <body name="arm_left_5_link" pos="-0.02 0.17011 -0.03711" quat="0.000563088 -0.000563088 0.707107 0.707107">
                      <inertial pos="1.10533e-05 -0.0275862 0.0678454" quat="0.699875 0.102434 -0.102296 0.699441" mass="0.310763" diaginertia="0.00149799 0.00140145 0.000304017"/>
                      <joint name="arm_left_5_joint" range="-3.66519 1.5708" actuatorfrcrange="-26 26" damping="1" frictionloss="1"/>
                      <body name="arm_left_6_link" pos="0 -0.0422 0.1654" quat="0.000563087 -0.000563089 -0.707108 0.707105">
                        <inertial pos="0.0317652 -0.00651511 -0.0408045" quat="0.649802 0.62025 0.320219 0.300842" mass="1.34587" diaginertia="0.00126618 0.00118982 0.000997639"/>
                        <joint name="arm_left_6_joint" range="-1.88496 3.00197" actuatorfrcrange="-26 26" damping="1" frictionloss="1" axis="0 0 -1"/>
                        <body name="arm_left_7_link" pos="0.07 -0.0534 -0.0422" quat="0.707105 0.707108 0 0">
                          <inertial pos="0.00174 -0.00223 0.0083" quat="0.5 0.5 -0.5 0.5" mass="0.12399" diaginertia="0.00012 8e-05 6e-05"/>
                          <joint name="arm_left_7_joint" range="-2.61799 2.61799" actuatorfrcrange="-26 26" damping="1" frictionloss="1"/>
                          <body name="arm_left_tool_link" pos="0 0 0.017">
                            <body name="gripper_left_base_link">
                              <inertial pos="-0.000111196 -5.2e-05 0.0468271" quat="0.503042 0.502578 -0.498416 0.495929" mass="0.351833" diaginertia="0.000254155 0.000212698 0.000159937"/>
                              <body name="gripper_left_inner_finger_left_link" pos="0 -0.013977 0.078832" quat="0.253401 0.660141 -0.253406 -0.660141">
                                <inertial pos="0 0.024759 0" quat="0.5 0.5 -0.5 0.5" mass="0.018619" diaginertia="4.9573e-06 4.8806e-06 2.5471e-07"/>
                                <joint name="gripper_left_inner_finger_left_joint" range="0 0.802851" actuatorfrcrange="-0.1 0.1"/>
                                <body name="gripper_left_fingertip_left_link" pos="0 0.05 0" quat="0.913545 0 0 0.406738">
                                  <inertial pos="-0.000864586 0.011929 -2.73244e-11" quat="0.704565 0.704565 0.0599056 0.0599056" mass="0.033503" diaginertia="3.69751e-06 2.84428e-06 1.65117e-06"/>
                                  <joint name="gripper_left_fingertip_left_joint" range="-0.802851 0" actuatorfrcrange="-0.1 0.1"/>
                                </body>
                              </body>
                              <body name="gripper_left_outer_finger_left_link" pos="0 -0.0288 0.0743" quat="0.253401 0.660141 -0.253406 -0.660141">
                                <inertial pos="-0.00128298 0.0143975 0" quat="0.522876 0.476026 -0.522876 0.476026" mass="0.0159888" diaginertia="6.14973e-06 6.03691e-06 4.38203e-07"/>
                                <joint name="gripper_left_finger_joint" range="0 0.802851" actuatorfrcrange="-0.1 0.1" damping="0.03"/>
                              </body>
                              <body name="gripper_left_inner_finger_right_link" pos="0 0.013977 0.078832" quat="0.66014 0.253404 0.660142 0.253404">
                                <inertial pos="0 0.024759 0" quat="0.5 0.5 -0.5 0.5" mass="0.018619" diaginertia="4.9573e-06 4.8806e-06 2.5471e-07"/>
                                <joint name="gripper_left_inner_finger_right_joint" range="0 0.802851" actuatorfrcrange="-0.1 0.1"/>
                                <body name="gripper_left_fingertip_right_link" pos="0 0.05 0" quat="0.913545 0 0 0.406738">
                                  <inertial pos="-0.000864586 0.011929 -2.73244e-11" quat="0.704565 0.704565 0.0599056 0.0599056" mass="0.033503" diaginertia="3.69751e-06 2.84428e-06 1.65117e-06"/>
                                  <joint name="gripper_left_fingertip_right_joint" range="-0.802851 0" actuatorfrcrange="-0.1 0.1"/>
                                </body>
                              </body>
                              <body name="gripper_left_outer_finger_right_link" pos="0 0.0288 0.0743" quat="0.66014 0.253404 0.660142 0.253404">
                                <inertial pos="-0.00128298 0.0143975 0" quat="0.522876 0.476026 -0.522876 0.476026" mass="0.0159888" diaginertia="6.14973e-06 6.03691e-06 4.38203e-07"/>
                                <joint name="gripper_left_outer_finger_right_joint" range="0 0.802851" actuatorfrcrange="-0.1 0.1"/>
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
            <body name="arm_right_1_link" pos="0.08976 -0.15918 -0.092008" quat="0.293338 -0.492879 0.703925 -0.418942">
              <inertial pos="0.0043916 0.016184 0.15576" quat="0.995877 -0.0736287 -0.0165883 0.0503317" mass="1.1325" diaginertia="0.00255401 0.00238017 0.000938535"/>
              <joint name="arm_right_1_joint" range="-4.71239 0.523599" actuatorfrcrange="-43 43" damping="1" frictionloss="1"/>
              <body name="arm_right_2_link" pos="0.03711 0.02 0.18" quat="0.5 -0.5 0.5 -0.5">
                <inertial pos="0.01786 -0.11956 -0.032097" quat="0.372627 0.555033 -0.540311 0.51103" mass="1.0436" diaginertia="0.00163669 0.00151951 0.000828169"/>
                <joint name="arm_right_2_joint" range="-2.44346 1.13446" actuatorfrcrange="-43 43" damping="1" frictionloss="1"/>
                <body name="arm_right_3_link" pos="0.02 -0.17011 -0.03711" quat="0.707107 0.707107 0 0">
                  <inertial pos="0.016184 -0.0043916 0.13565" quat="0.668601 0.0403337 0.063793 0.739781" mass="1.1325" diaginertia="0.00255401 0.00238017 0.000938535"/>
                  <joint name="arm_right_3_joint" range="-2.61799 2.61799" actuatorfrcrange="-26 26" damping="1" frictionloss="1"/>
                  <body name="arm_right_4_link" pos="0.02 -0.03711 0.15989" quat="0.707107 0.707107 0 0">
                    <inertial pos="-0.01786 0.11956 -0.032097" quat="0.540311 0.51103 -0.372627 0.555033" mass="1.0436" diaginertia="0.00163669 0.00151951 0.000828169"/>
                    <joint name="arm_right_4_joint" range="-2.44346 1.13446" actuatorfrcrange="-26 26" damping="1" frictionloss="1"/>
                    <body name="arm_right_5_link" pos="-0.02 0.17011 -0.03711" quat="0.000563088 -0.000563088 0.707107 0.707107">
                      <inertial pos="1.10533e-05 -0.0275862 0.0678454" quat="0.699875 0.102434 -0.102296 0.699441" mass="0.310763" diaginertia="0.00149799 0.00140145 0.000304017"/>
                      <joint name="arm_right_5_joint" range="-1.5708 3.66519" actuatorfrcrange="-26 26" damping="1" frictionloss="1"/>
                      <body name="arm_right_6_link" pos="0 -0.0422 0.1654" quat="0.000563087 -0.000563089 -0.707108 0.707105">
                        <inertial pos="0.0317652 -0.00651511 -0.0408045" quat="0.649802 0.62025 0.320219 0.300842" mass="1.34587" diaginertia="0.00126618 0.00118982 0.000997639"/>
                        <joint name="arm_right_6_joint" range="-1.88496 3.00197" actuatorfrcrange="-26 26" damping="1" frictionloss="1" axis="0 0 -1"/>
                        <body name="arm_right_7_link" pos="0.07 -0.0534 -0.0422" quat="0.707105 0.707108 0 0">
                          <inertial pos="0.00174 -0.00223 0.0083" quat="0.5 0.5 -0.5 0.5" mass="0.12399" diaginertia="0.00012 8e-05 6e-05"/>
                          <joint name="arm_right_7_joint" range="-2.61799 2.61799" actuatorfrcrange="-26 26" damping="1" frictionloss="1"/>
                          <body name="arm_right_tool_link" pos="0 0 0.017">
                            <body name="gripper_right_base_link">
                              <inertial pos="-0.000111196 -5.2e-05 0.0468271" quat="0.503042 0.502578 -0.498416 0.495929" mass="0.351833" diaginertia="0.000254155 0.000212698 0.000159937"/>
                              <body name="gripper_right_inner_finger_left_link" pos="0 -0.013977 0.078832" quat="0.253401 0.660141 -0.253406 -0.660141">
                                <inertial pos="0 0.024759 0" quat="0.5 0.5 -0.5 0.5" mass="0.018619" diaginertia="4.9573e-06 4.8806e-06 2.5471e-07"/>
                                <joint name="gripper_right_inner_finger_left_joint" range="0 0.802851" actuatorfrcrange="-0.1 0.1"/>
                                <body name="gripper_right_fingertip_left_link" pos="0 0.05 0" quat="0.913545 0 0 0.406738">
                                  <inertial pos="-0.000864586 0.011929 -2.73244e-11" quat="0.704565 0.704565 0.0599056 0.0599056" mass="0.033503" diaginertia="3.69751e-06 2.84428e-06 1.65117e-06"/>
                                  <joint name="gripper_right_fingertip_left_joint" range="-0.802851 0" actuatorfrcrange="-0.1 0.1"/>
                                </body>
                              </body>
                              <body name="gripper_right_outer_finger_left_link" pos="0 -0.0288 0.0743" quat="0.253401 0.660141 -0.253406 -0.660141">
                                <inertial pos="-0.00128298 0.0143975 0" quat="0.522876 0.476026 -0.522876 0.476026" mass="0.0159888" diaginertia="6.14973e-06 6.03691e-06 4.38203e-07"/>
                                <joint name="gripper_right_finger_joint" range="0 0.802851" actuatorfrcrange="-0.1 0.1" damping="0.03"/>
                              </body>
                              <body name="gripper_right_inner_finger_right_link" pos="0 0.013977 0.078832" quat="0.66014 0.253404 0.660142 0.253404">
                                <inertial pos="0 0.024759 0" quat="0.5 0.5 -0.5 0.5" mass="0.018619" diaginertia="4.9573e-06 4.8806e-06 2.5471e-07"/>
                                <joint name="gripper_right_inner_finger_right_joint" range="0 0.802851" actuatorfrcrange="-0.1 0.1"/>
                                <body name="gripper_right_fingertip_right_link" pos="0 0.05 0" quat="0.913545 0 0 0.406738">
                                  <inertial pos="-0.000864586 0.011929 -2.73244e-11" quat="0.704565 0.704565 0.0599056 0.0599056" mass="0.033503" diaginertia="3.69751e-06 2.84428e-06 1.65117e-06"/>
                                  <joint name="gripper_right_fingertip_right_joint" range="-0.802851 0" actuatorfrcrange="-0.1 0.1"/>
                                </body>
                              </body>
                              <body name="gripper_right_outer_finger_right_link" pos="0 0.0288 0.0743" quat="0.66014 0.253404 0.660142 0.253404">
                                <inertial pos="-0.00128298 0.0143975 0" quat="0.522876 0.476026 -0.522876 0.476026" mass="0.0159888" diaginertia="6.14973e-06 6.03691e-06 4.38203e-07"/>
                                <joint name="gripper_right_outer_finger_right_joint" range="0 0.802851" actuatorfrcrange="-0.1 0.1"/>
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
        <body name="torso_fixed_column_link" pos="-0.028 0 0.205"/>
      </body>
    </body>
  </worldbody>

  <equality>
    <joint joint1="gripper_left_inner_finger_left_joint" joint2="gripper_left_finger_joint"/>
    <joint joint1="gripper_left_fingertip_left_joint" joint2="gripper_left_finger_joint" polycoef="0 -1 0 0 0"/>
    <joint joint1="gripper_left_inner_finger_right_joint" joint2="gripper_left_finger_joint"/>
    <joint joint1="gripper_left_outer_finger_right_joint" joint2="gripper_left_finger_joint"/>
    <joint joint1="gripper_left_fingertip_right_joint" joint2="gripper_left_finger_joint" polycoef="0 -1 0 0 0"/>
    <joint joint1="gripper_right_inner_finger_left_joint" joint2="gripper_right_finger_joint"/>
    <joint joint1="gripper_right_fingertip_left_joint" joint2="gripper_right_finger_joint" polycoef="0 -1 0 0 0"/>
    <joint joint1="gripper_right_inner_finger_right_joint" joint2="gripper_right_finger_joint"/>
    <joint joint1="gripper_right_outer_finger_right_joint" joint2="gripper_right_finger_joint"/>
    <joint joint1="gripper_right_fingertip_right_joint" joint2="gripper_right_finger_joint" polycoef="0 -1 0 0 0"/>
  </equality>
</mujoco>
