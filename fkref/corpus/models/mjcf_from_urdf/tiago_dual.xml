<!-- tiago_dual: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 tiago_description/tiago_dual.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="tiago_dual">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_footprint">
      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
      <body name="base_link" pos="0 0 0.0985">
        <inertial pos="-1.06e-06 1.09e-06 3.87e-05" quat="0.0376483 0.698692 -0.0458148 0.712961" mass="28.2665" diaginertia="0.550983 0.483441 0.465118"/>
        <body name="base_antenna_left_link" pos="-0.201 0.1062 0.195">
          <inertial pos="0 0 0" quat="0.595646 0.6949 0.196717 0.351599" mass="1e-06" diaginertia="4.19599e-08 4.19599e-08 4.19599e-08"/>
        </body>
        <body name="base_antenna_right_link" pos="-0.201 -0.1062 0.195">
          <inertial pos="0 0 0" quat="0.595646 0.6949 0.196717 0.351599" mass="1e-06" diaginertia="4.19599e-08 4.19599e-08 4.19599e-08"/>
        </body>
        <body name="base_imu_link" pos="0.10171 0 0.11282" quat="0.707107 0 0 -0.707107">
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-06 1e-06 1e-06"/>
        </body>
        <body name="suspension_right_link">
          <inertial pos="0 0 -0.02" mass="10" diaginertia="1 1 1"/>
          <joint name="suspension_right_joint" type="slide" range="-0.005 0.005" actuatorfrcrange="-100 100" damping="100"/>
          <body name="wheel_right_link" pos="0 -0.2022 0" quat="0.707107 -0.707107 0 0">
            <inertial pos="0 0 -0.00207" quat="0.296456 0.641959 -0.296458 0.641963" mass="1.82362" diaginertia="0.0083924 0.00499747 0.00499738"/>
            <joint name="wheel_right_joint" actuatorfrcrange="-6 6" limited="false"/>
          </body>
        </body>
        <body name="suspension_left_link">
          <inertial pos="0 0 -0.02" mass="10" diaginertia="1 1 1"/>
          <joint name="suspension_left_joint" type="slide" range="-0.005 0.005" actuatorfrcrange="-100 100" damping="100"/>
          <body name="wheel_left_link" pos="0 0.2022 0" quat="0.707107 -0.707107 0 0">
            <inertial pos="0 0 0.00207" quat="0.641959 0.296456 -0.641963 0.296458" mass="1.82362" diaginertia="0.0083924 0.00499747 0.00499738"/>
            <joint name="wheel_left_joint" actuatorfrcrange="-6 6" limited="false"/>
          </body>
        </body>
        <body name="caster_front_right_1_link" pos="0.1695 -0.102 -0.0335">
          <inertial pos="-0.00634599 5.347e-05 -0.0203752" quat="0.966491 -0.0034052 -0.256544 -0.00828085" mass="0.0514476" diaginertia="1.66556e-05 1.30896e-05 1.04548e-05"/>
          <joint name="caster_front_right_1_joint" damping="0.005"/>
          <body name="caster_front_right_2_link" pos="-0.016 0 -0.04" quat="0.707107 -0.707107 0 0">
            <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.0885578" diaginertia="1.541e-05 1.075e-05 1.075e-05"/>
            <joint name="caster_front_right_2_joint"/>
          </body>
        </body>
        <body name="caster_front_left_1_link" pos="0.1695 0.102 -0.0335">
          <inertial pos="-0.00634599 5.347e-05 -0.0203752" quat="0.966491 -0.0034052 -0.256544 -0.00828085" mass="0.0514476" diaginertia="1.66556e-05 1.30896e-05 1.04548e-05"/>
          <joint name="caster_front_left_1_joint" damping="0.005"/>
          <body name="caster_front_left_2_link" pos="-0.016 0 -0.04" quat="0.707107 -0.707107 0 0">
            <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.0885578" diaginertia="1.541e-05 1.075e-05 1.075e-05"/>
            <joint name="caster_front_left_2_joint"/>
          </body>
        </body>
        <body name="caster_back_right_1_link" pos="-0.1735 -0.102 -0.0335">
          <inertial pos="-0.00634599 5.347e-05 -0.0203752" quat="0.966491 -0.0034052 -0.256544 -0.00828085" mass="0.0514476" diaginertia="1.66556e-05 1.30896e-05 1.04548e-05"/>
          <joint name="caster_back_right_1_joint" damping="0.005"/>
          <body name="caster_back_right_2_link" pos="-0.016 0 -0.04" quat="0.707107 -0.707107 0 0">
            <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.0885578" diaginertia="1.541e-05 1.075e-05 1.075e-05"/>
            <joint name="caster_back_right_2_joint"/>
          </body>
        </body>
        <body name="caster_back_left_1_link" pos="-0.1735 0.102 -0.0335">
          <inertial pos="-0.00634599 5.347e-05 -0.0203752" quat="0.966491 -0.0034052 -0.256544 -0.00828085" mass="0.0514476" diaginertia="1.66556e-05 1.30896e-05 1.04548e-05"/>
          <joint name="caster_back_left_1_joint" damping="0.005"/>
          <body name="caster_back_left_2_link" pos="-0.016 0 -0.04" quat="0.707107 -0.707107 0 0">
            <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.0885578" diaginertia="1.541e-05 1.075e-05 1.075e-05"/>
            <joint name="caster_back_left_2_joint"/>
          </body>
        </body>
        <body name="torso_fixed_link" pos="-0.062 0 0.193">
          <inertial pos="0.02435 -0.00464 0.159" quat="0.713821 0.0267971 0.0289805 0.699215" mass="14.0136" diaginertia="0.405784 0.385331 0.0750672"/>
          <body name="torso_lift_link" pos="0 0 0.597">
            <inertial pos="0.04361 -0.00116 -0.17334" quat="0.995594 0.0693915 0.06131 -0.0148054" mass="9.59421" diaginertia="0.328778 0.236545 0.172571"/>
            <joint name="torso_lift_joint" type="slide" range="0 0.35" actuatorfrcrange="-2000 2000" damping="1000"/>
            <body name="head_1_link" pos="0.182 0 0">
              <inertial pos="-0.00508 0.00237 0.07229" quat="0.688669 -0.0973979 -0.101834 0.711251" mass="0.6222" diaginertia="0.00140223 0.00121968 0.000861083"/>
              <joint name="head_1_joint" range="-1.309 1.309" actuatorfrcrange="-5.197 5.197" damping="0.5" frictionloss="1"/>
              <body name="head_2_link" pos="0.005 0 0.098" quat="0.707107 0.707107 0 0">
                <inertial pos="0.047 0.05542 0.00022" quat="0.906454 0.000407618 -0.00183044 0.4223" mass="0.66123" diaginertia="0.00543999 0.00404104 0.00313197"/>
                <joint name="head_2_joint" range="-1.0472 0.785398" actuatorfrcrange="-2.77 2.77" damping="0.5" frictionloss="1"/>
                <body name="xtion_link" pos="0.0908 0.08 0" quat="0.707107 -0.707107 0 0">
                  <inertial pos="-0.00936 -3e-05 -0.00273" quat="0.674751 0.674751 -0.211449 0.211449" mass="0.2197" diaginertia="4.3103e-06 4.25556e-06 8.027e-08"/>
                  <body name="xtion_optical_frame" quat="0.5 -0.5 0.5 -0.5">
                    <inertial pos="0 0 0" mass="0.001" diaginertia="1e-05 1e-05 1e-05"/>
                  </body>
                  <body name="xtion_depth_frame" pos="0 0.047 0">
                    <inertial pos="0 0 0" mass="0.001" diaginertia="1e-05 1e-05 1e-05"/>
                    <body name="xtion_depth_optical_frame" quat="0.5 -0.5 0.5 -0.5">
                      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-05 1e-05 1e-05"/>
                    </body>
                  </body>
                  <body name="xtion_rgb_frame" pos="0 0.022 0">
                    <inertial pos="0 0 0" mass="0.001" diaginertia="1e-05 1e-05 1e-05"/>
                    <body name="xtion_rgb_optical_frame" quat="0.5 -0.5 0.5 -0.5">
                      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-05 1e-05 1e-05"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
            <body name="arm_left_1_link" pos="0.02556 0.19 -0.171" quat="0 0.707107 0.707107 0">
              <inertial pos="0.061191 -0.022397 0.012835" quat="0.751513 0.345223 0.538347 0.161963" mass="1.56343" diaginertia="0.00769365 0.00605656 0.00163708"/>
              <joint name="arm_left_1_joint" range="-1.1781 1.5708" actuatorfrcrange="-43 43" damping="1" frictionloss="1"/>
              <body name="arm_left_2_link" pos="0.125 -0.0195 0.031" quat="0.707107 0.707107 0 0">
                <inertial pos="0.030432 0.000229 0.005942" quat="-0.121042 0.662923 -0.105352 0.731289" mass="1.8004" diaginertia="0.00437039 0.00432895 0.00178367"/>
                <joint name="arm_left_2_joint" range="-1.1781 1.5708" actuatorfrcrange="-43 43" damping="1" frictionloss="1"/>
                <body name="arm_left_3_link" pos="0.0895 0 -0.0015" quat="0.5 0.5 0.5 0.5">
                  <inertial pos="0.007418 -0.004361 0.134194" quat="0.68051 0.0201941 0.052743 0.730559" mass="1.8" diaginertia="0.0199798 0.0197147 0.00264646"/>
                  <joint name="arm_left_3_joint" range="-0.785398 3.92699" actuatorfrcrange="-26 26" damping="1" frictionloss="1"/>
                  <body name="arm_left_4_link" pos="-0.02 -0.027 0.222" quat="0.5 0.5 -0.5 0.5">
                    <inertial pos="0.095658 -0.014666 -0.018133" quat="-0.202229 0.744371 -0.161572 0.615556" mass="1.4327" diaginertia="0.00906004 0.00831328 0.00177669"/>
                    <joint name="arm_left_4_joint" range="-0.392699 2.35619" actuatorfrcrange="-26 26" damping="1" frictionloss="1"/>
                    <body name="arm_left_5_link" pos="0.162 -0.02 -0.027" quat="0.707107 0 -0.707107 0">
                      <inertial pos="0.001078 -0.000151 0.077173" quat="0.99983 0.00293153 -0.0179292 -0.00313391" mass="1.65582" diaginertia="0.00614362 0.00564011 0.00179127"/>
                      <joint name="arm_left_5_joint" range="-2.0944 2.0944" actuatorfrcrange="-3 3" damping="1" frictionloss="1"/>
                      <body name="arm_left_6_link" pos="0 0 -0.15" quat="0.5 -0.5 -0.5 -0.5">
                        <inertial pos="-0.000153 -0.003122 0.000183" quat="0.83147 0.55557 0 0" mass="0.370063" diaginertia="0.000215 0.000174828 0.000169172"/>
                        <joint name="arm_left_6_joint" range="-1.41372 1.41372" actuatorfrcrange="-6.6 6.6" damping="1" frictionloss="1"/>
                        <body name="arm_left_7_link" quat="0.5 0.5 0.5 0.5">
                          <inertial pos="1e-05 -3e-06 -0.007774" mass="0.234252" diaginertia="0.000142 0.000113 5.2e-05"/>
                          <joint name="arm_left_7_joint" range="-2.0944 2.0944" actuatorfrcrange="-6.6 6.6" damping="1" frictionloss="1"/>
                          <body name="arm_left_tool_link" pos="0 0 -0.046" quat="0.5 -0.5 0.5 0.5">
                            <inertial pos="0 0 0" mass="0.1" diaginertia="0 0 0"/>
                            <body name="wrist_left_ft_link" pos="0.00785 0 0" quat="0.5 0.5 0.5 0.5">
                              <inertial pos="0 0 0" mass="0.1" diaginertia="0 0 0"/>
                              <body name="wrist_left_ft_tool_link" pos="0 0 0.012725" quat="0.5 -0.5 -0.5 -0.5">
                                <inertial pos="0 0 0" mass="0.1" diaginertia="0 0 0"/>
                                <body name="hand_left_tool_link">
                                  <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-05 1e-05 1e-05"/>
                                </body>
                                <body name="hand_left_palm_link">
                                  <inertial pos="0.0641 -0.0022 0.0021" quat="0.479042 0.525574 0.495398 0.49887" mass="0.4" diaginertia="0.000812357 0.000656124 0.00030439"/>
                                  <body name="hand_left_thumb_link">
                                    <inertial pos="0 0 0" mass="0.05" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_left_thumb_joint" range="-2.61799 6.28319" actuatorfrcrange="-2 2" damping="0.5"/>
                                  </body>
                                  <body name="hand_left_index_link">
                                    <inertial pos="0 0 0" mass="0.05" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_left_index_joint" range="-3.05433 6.80678" actuatorfrcrange="-2 2" damping="0.5"/>
                                  </body>
                                  <body name="hand_left_mrl_link">
                                    <inertial pos="0 0 0" mass="0.05" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_left_mrl_joint" range="-2.53073 9.25025" actuatorfrcrange="-2 2" damping="0.5"/>
                                  </body>
                                  <body name="hand_left_thumb_abd_link" pos="0.0901 0.0134 -0.038" quat="0.843391 0 0.5373 0">
                                    <inertial pos="-0.0132 0.0037 -0.0017" mass="0.014" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_left_thumb_abd_joint" range="0 1.5708" actuatorfrcrange="-2 2" damping="0.5"/>
                                    <body name="hand_left_thumb_virtual_1_link" pos="0.0225 0.003 0" quat="0.840756 0.541415 0 0">
                                      <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                      <joint name="hand_left_thumb_virtual_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                      <body name="hand_left_thumb_flex_1_link" pos="0.013 0 0">
                                        <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                        <joint name="hand_left_thumb_flex_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                        <body name="hand_left_thumb_virtual_2_link" pos="0.009 0 0">
                                          <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                          <joint name="hand_left_thumb_virtual_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                          <body name="hand_left_thumb_flex_2_link" pos="0.013 0 0">
                                            <inertial pos="0.0096 0.003 0" mass="0.015" diaginertia="0.001 0.001 0.001"/>
                                            <joint name="hand_left_thumb_flex_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                  <body name="hand_left_index_abd_link" pos="0.1265 0.0042 -0.0265" quat="0.683013 0.683013 0.183013 -0.183013">
                                    <inertial pos="-0.0018 0 0.0028" mass="0.018" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_left_index_abd_joint" range="-0.523599 0.523599" actuatorfrcrange="-2 2" damping="0.5"/>
                                    <body name="hand_left_index_virtual_1_link" pos="0.009 0 0" quat="0.707107 -0.707107 0 0">
                                      <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                      <joint name="hand_left_index_virtual_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                      <body name="hand_left_index_flex_1_link" pos="0.013 0 0">
                                        <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                        <joint name="hand_left_index_flex_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                        <body name="hand_left_index_virtual_2_link" pos="0.009 0 0">
                                          <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                          <joint name="hand_left_index_virtual_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                          <body name="hand_left_index_flex_2_link" pos="0.013 0 0">
                                            <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                            <joint name="hand_left_index_flex_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                            <body name="hand_left_index_virtual_3_link" pos="0.009 0 0">
                                              <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                              <joint name="hand_left_index_virtual_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              <body name="hand_left_index_flex_3_link" pos="0.013 0 0">
                                                <inertial pos="0.0096 0.003 0" mass="0.015" diaginertia="0.001 0.001 0.001"/>
                                                <joint name="hand_left_index_flex_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                  <body name="hand_left_middle_abd_link" pos="0.1335 0.0042 -0.007" quat="0.707107 0.707107 0 0">
                                    <inertial pos="-0.0018 0 0.0028" mass="0.018" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_left_middle_abd_joint" range="-0.523599 0.523599" actuatorfrcrange="-2 2" damping="0.5"/>
                                    <body name="hand_left_middle_virtual_1_link" pos="0.009 0 0" quat="0.707107 -0.707107 0 0">
                                      <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                      <joint name="hand_left_middle_virtual_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                      <body name="hand_left_middle_flex_1_link" pos="0.013 0 0">
                                        <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                        <joint name="hand_left_middle_flex_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                        <body name="hand_left_middle_virtual_2_link" pos="0.009 0 0">
                                          <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                          <joint name="hand_left_middle_virtual_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                          <body name="hand_left_middle_flex_2_link" pos="0.013 0 0">
                                            <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                            <joint name="hand_left_middle_flex_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                            <body name="hand_left_middle_virtual_3_link" pos="0.009 0 0">
                                              <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                              <joint name="hand_left_middle_virtual_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              <body name="hand_left_middle_flex_3_link" pos="0.013 0 0">
                                                <inertial pos="0.0096 0.003 0" mass="0.015" diaginertia="0.001 0.001 0.001"/>
                                                <joint name="hand_left_middle_flex_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                  <body name="hand_left_ring_abd_link" pos="0.1265 0.0042 0.0125" quat="0.701057 0.701057 -0.092296 0.092296">
                                    <inertial pos="-0.0018 0 0.0028" mass="0.018" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_left_ring_abd_joint" range="-0.523599 0.523599" actuatorfrcrange="-2 2" damping="0.5"/>
                                    <body name="hand_left_ring_virtual_1_link" pos="0.009 0 0" quat="0.707107 -0.707107 0 0">
                                      <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                      <joint name="hand_left_ring_virtual_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                      <body name="hand_left_ring_flex_1_link" pos="0.013 0 0">
                                        <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                        <joint name="hand_left_ring_flex_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                        <body name="hand_left_ring_virtual_2_link" pos="0.009 0 0">
                                          <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                          <joint name="hand_left_ring_virtual_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                          <body name="hand_left_ring_flex_2_link" pos="0.013 0 0">
                                            <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                            <joint name="hand_left_ring_flex_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                            <body name="hand_left_ring_virtual_3_link" pos="0.009 0 0">
                                              <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                              <joint name="hand_left_ring_virtual_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              <body name="hand_left_ring_flex_3_link" pos="0.013 0 0">
                                                <inertial pos="0.0096 0.003 0" mass="0.015" diaginertia="0.001 0.001 0.001"/>
                                                <joint name="hand_left_ring_flex_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                  <body name="hand_left_little_abd_link" pos="0.1165 0.0042 0.032" quat="0.683013 0.683013 -0.183013 0.183013">
                                    <inertial pos="-0.0018 0 0.0028" mass="0.018" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_left_little_abd_joint" range="-0.523599 0.523599" actuatorfrcrange="-2 2" damping="0.5"/>
                                    <body name="hand_left_little_virtual_1_link" pos="0.009 0 0" quat="0.707107 -0.707107 0 0">
                                      <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                      <joint name="hand_left_little_virtual_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                      <body name="hand_left_little_flex_1_link" pos="0.013 0 0">
                                        <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                        <joint name="hand_left_little_flex_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                        <body name="hand_left_little_virtual_2_link" pos="0.009 0 0">
                                          <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                          <joint name="hand_left_little_virtual_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                          <body name="hand_left_little_flex_2_link" pos="0.013 0 0">
                                            <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                            <joint name="hand_left_little_flex_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                            <body name="hand_left_little_virtual_3_link" pos="0.009 0 0">
                                              <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                              <joint name="hand_left_little_virtual_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              <body name="hand_left_little_flex_3_link" pos="0.013 0 0">
                                                <inertial pos="0.0096 0.003 0" mass="0.015" diaginertia="0.001 0.001 0.001"/>
                                                <joint name="hand_left_little_flex_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                  <body name="hand_left_grasping_frame" pos="0.13 0.02 0">
                                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                                  </body>
                                </body>
                                <body name="hand_left_safety_box" pos="0.1 0.02 -0.02">
                                  <inertial pos="0 0 0" mass="0.0001" diaginertia="0.0001 0.0001 0.0001"/>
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
            <body name="arm_right_1_link" pos="0.02556 -0.19 -0.171" quat="0.707107 0 0 -0.707107">
              <inertial pos="0.061191 -0.022397 -0.012835" quat="0.161963 0.538347 0.345223 0.751513" mass="1.56343" diaginertia="0.00769365 0.00605656 0.00163708"/>
              <joint name="arm_right_1_joint" range="-1.1781 1.5708" actuatorfrcrange="-43 43" damping="1" frictionloss="1"/>
              <body name="arm_right_2_link" pos="0.125 -0.0195 -0.031" quat="0.707107 -0.707107 0 0">
                <inertial pos="0.030432 0.000229 -0.005942" quat="0.126897 0.72859 0.136233 0.659161" mass="1.8004" diaginertia="0.00437229 0.00432701 0.0017837"/>
                <joint name="arm_right_2_joint" range="-1.1781 1.5708" actuatorfrcrange="-43 43" damping="1" frictionloss="1"/>
                <body name="arm_right_3_link" pos="0.0895 0 -0.0015" quat="0.5 -0.5 -0.5 0.5">
                  <inertial pos="0.007418 -0.004361 -0.134194" quat="0.516615 0.0556881 0.00536911 0.854388" mass="1.8" diaginertia="0.0200771 0.0196154 0.00264853"/>
                  <joint name="arm_right_3_joint" range="-0.785398 3.92699" actuatorfrcrange="-26 26" damping="1" frictionloss="1"/>
                  <body name="arm_right_4_link" pos="-0.02 -0.027 -0.222" quat="0.5 -0.5 -0.5 -0.5">
                    <inertial pos="-0.095658 0.014666 0.018133" quat="-0.161572 0.615556 -0.202229 0.744371" mass="1.4327" diaginertia="0.00906004 0.00831328 0.00177669"/>
                    <joint name="arm_right_4_joint" range="-0.392699 2.35619" actuatorfrcrange="-26 26" damping="1" frictionloss="1"/>
                    <body name="arm_right_5_link" pos="-0.162 0.02 0.027" quat="0.707107 0 -0.707107 0">
                      <inertial pos="0.001078 -0.000151 -0.077173" quat="0.99983 0.00293153 -0.0179292 -0.00313391" mass="1.65582" diaginertia="0.00614362 0.00564011 0.00179127"/>
                      <joint name="arm_right_5_joint" range="-2.0944 2.0944" actuatorfrcrange="-3 3" damping="1" frictionloss="1"/>
                      <body name="arm_right_6_link" pos="0 0 0.15" quat="0.5 -0.5 -0.5 -0.5">
                        <inertial pos="-0.000153 -0.003122 0.000183" quat="0.83147 0.55557 0 0" mass="0.370063" diaginertia="0.000215 0.000174828 0.000169172"/>
                        <joint name="arm_right_6_joint" range="-1.41372 1.41372" actuatorfrcrange="-6.6 6.6" damping="1" frictionloss="1"/>
                        <body name="arm_right_7_link" quat="0.5 0.5 0.5 0.5">
                          <inertial pos="1e-05 -3e-06 -0.007774" mass="0.234252" diaginertia="0.000142 0.000113 5.2e-05"/>
                          <joint name="arm_right_7_joint" range="-2.0944 2.0944" actuatorfrcrange="-6.6 6.6" damping="1" frictionloss="1"/>
                          <body name="arm_right_tool_link" pos="0 0 0.046" quat="-0.5 0.5 0.5 0.5">
                            <inertial pos="0 0 0" mass="0.1" diaginertia="0 0 0"/>
                            <body name="wrist_right_ft_link" pos="0.00785 0 0" quat="0.5 0.5 0.5 0.5">
                              <inertial pos="0 0 0" mass="0.1" diaginertia="0 0 0"/>
                              <body name="wrist_right_ft_tool_link" pos="0 0 0.012725" quat="0.5 -0.5 -0.5 -0.5">
                                <inertial pos="0 0 0" mass="0.1" diaginertia="0 0 0"/>
                                <body name="hand_right_tool_link">
                                  <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-05 1e-05 1e-05"/>
                                </body>
                                <body name="hand_right_palm_link">
                                  <inertial pos="0.0641 -0.0022 0.0021" quat="0.479042 0.525574 0.495398 0.49887" mass="0.4" diaginertia="0.000812357 0.000656124 0.00030439"/>
                                  <body name="hand_right_thumb_link">
                                    <inertial pos="0 0 0" mass="0.05" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_right_thumb_joint" range="-2.61799 6.28319" actuatorfrcrange="-2 2" damping="0.5"/>
                                  </body>
                                  <body name="hand_right_index_link">
                                    <inertial pos="0 0 0" mass="0.05" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_right_index_joint" range="-3.05433 6.80678" actuatorfrcrange="-2 2" damping="0.5"/>
                                  </body>
                                  <body name="hand_right_mrl_link">
                                    <inertial pos="0 0 0" mass="0.05" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_right_mrl_joint" range="-2.53073 9.25025" actuatorfrcrange="-2 2" damping="0.5"/>
                                  </body>
                                  <body name="hand_right_thumb_abd_link" pos="0.0901 0.0134 0.038" quat="0.843391 0 -0.5373 0">
                                    <inertial pos="-0.0132 0.0037 -0.0017" mass="0.014" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_right_thumb_abd_joint" range="0 1.5708" actuatorfrcrange="-2 2" damping="0.5"/>
                                    <body name="hand_right_thumb_virtual_1_link" pos="0.0225 0.003 0" quat="0.840756 -0.541415 0 0">
                                      <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                      <joint name="hand_right_thumb_virtual_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                      <body name="hand_right_thumb_flex_1_link" pos="0.013 0 0">
                                        <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                        <joint name="hand_right_thumb_flex_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                        <body name="hand_right_thumb_virtual_2_link" pos="0.009 0 0">
                                          <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                          <joint name="hand_right_thumb_virtual_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                          <body name="hand_right_thumb_flex_2_link" pos="0.013 0 0">
                                            <inertial pos="0.0096 0.003 0" mass="0.015" diaginertia="0.001 0.001 0.001"/>
                                            <joint name="hand_right_thumb_flex_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                  <body name="hand_right_index_abd_link" pos="0.1265 0.0042 0.0265" quat="0.683013 -0.683013 -0.183013 -0.183013">
                                    <inertial pos="-0.0018 0 0.0028" mass="0.018" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_right_index_abd_joint" range="-0.523599 0.523599" actuatorfrcrange="-2 2" damping="0.5"/>
                                    <body name="hand_right_index_virtual_1_link" pos="0.009 0 0" quat="0.707107 0.707107 0 0">
                                      <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                      <joint name="hand_right_index_virtual_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                      <body name="hand_right_index_flex_1_link" pos="0.013 0 0">
                                        <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                        <joint name="hand_right_index_flex_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                        <body name="hand_right_index_virtual_2_link" pos="0.009 0 0">
                                          <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                          <joint name="hand_right_index_virtual_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                          <body name="hand_right_index_flex_2_link" pos="0.013 0 0">
                                            <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                            <joint name="hand_right_index_flex_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                            <body name="hand_right_index_virtual_3_link" pos="0.009 0 0">
                                              <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                              <joint name="hand_right_index_virtual_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              <body name="hand_right_index_flex_3_link" pos="0.013 0 0">
                                                <inertial pos="0.0096 0.003 0" mass="0.015" diaginertia="0.001 0.001 0.001"/>
                                                <joint name="hand_right_index_flex_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                  <body name="hand_right_middle_abd_link" pos="0.1335 0.0042 0.007" quat="0.707107 -0.707107 0 0">
                                    <inertial pos="-0.0018 0 0.0028" mass="0.018" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_right_middle_abd_joint" range="-0.523599 0.523599" actuatorfrcrange="-2 2" damping="0.5"/>
                                    <body name="hand_right_middle_virtual_1_link" pos="0.009 0 0" quat="0.707107 0.707107 0 0">
                                      <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                      <joint name="hand_right_middle_virtual_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                      <body name="hand_right_middle_flex_1_link" pos="0.013 0 0">
                                        <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                        <joint name="hand_right_middle_flex_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                        <body name="hand_right_middle_virtual_2_link" pos="0.009 0 0">
                                          <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                          <joint name="hand_right_middle_virtual_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                          <body name="hand_right_middle_flex_2_link" pos="0.013 0 0">
                                            <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                            <joint name="hand_right_middle_flex_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                            <body name="hand_right_middle_virtual_3_link" pos="0.009 0 0">
                                              <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                              <joint name="hand_right_middle_virtual_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              <body name="hand_right_middle_flex_3_link" pos="0.013 0 0">
                                                <inertial pos="0.0096 0.003 0" mass="0.015" diaginertia="0.001 0.001 0.001"/>
                                                <joint name="hand_right_middle_flex_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                  <body name="hand_right_ring_abd_link" pos="0.1265 0.0042 -0.0125" quat="0.701057 -0.701057 0.092296 0.092296">
                                    <inertial pos="-0.0018 0 0.0028" mass="0.018" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_right_ring_abd_joint" range="-0.523599 0.523599" actuatorfrcrange="-2 2" damping="0.5"/>
                                    <body name="hand_right_ring_virtual_1_link" pos="0.009 0 0" quat="0.707107 0.707107 0 0">
                                      <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                      <joint name="hand_right_ring_virtual_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                      <body name="hand_right_ring_flex_1_link" pos="0.013 0 0">
                                        <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                        <joint name="hand_right_ring_flex_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                        <body name="hand_right_ring_virtual_2_link" pos="0.009 0 0">
                                          <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                          <joint name="hand_right_ring_virtual_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                          <body name="hand_right_ring_flex_2_link" pos="0.013 0 0">
                                            <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                            <joint name="hand_right_ring_flex_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                            <body name="hand_right_ring_virtual_3_link" pos="0.009 0 0">
                                              <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                              <joint name="hand_right_ring_virtual_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              <body name="hand_right_ring_flex_3_link" pos="0.013 0 0">
                                                <inertial pos="0.0096 0.003 0" mass="0.015" diaginertia="0.001 0.001 0.001"/>
                                                <joint name="hand_right_ring_flex_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                  <body name="hand_right_little_abd_link" pos="0.1165 0.0042 -0.032" quat="0.683013 -0.683013 0.183013 0.183013">
                                    <inertial pos="-0.0018 0 0.0028" mass="0.018" diaginertia="0.001 0.001 0.001"/>
                                    <joint name="hand_right_little_abd_joint" range="-0.523599 0.523599" actuatorfrcrange="-2 2" damping="0.5"/>
                                    <body name="hand_right_little_virtual_1_link" pos="0.009 0 0" quat="0.707107 0.707107 0 0">
                                      <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                      <joint name="hand_right_little_virtual_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                      <body name="hand_right_little_flex_1_link" pos="0.013 0 0">
                                        <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                        <joint name="hand_right_little_flex_1_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                        <body name="hand_right_little_virtual_2_link" pos="0.009 0 0">
                                          <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                          <joint name="hand_right_little_virtual_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                          <body name="hand_right_little_flex_2_link" pos="0.013 0 0">
                                            <inertial pos="0.0047 0.0031 0" mass="0.009" diaginertia="0.001 0.001 0.001"/>
                                            <joint name="hand_right_little_flex_2_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                            <body name="hand_right_little_virtual_3_link" pos="0.009 0 0">
                                              <inertial pos="0.0065 0 0" mass="0.01" diaginertia="0.001 0.001 0.001"/>
                                              <joint name="hand_right_little_virtual_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              <body name="hand_right_little_flex_3_link" pos="0.013 0 0">
                                                <inertial pos="0.0096 0.003 0" mass="0.015" diaginertia="0.001 0.001 0.001"/>
                                                <joint name="hand_right_little_flex_3_joint" range="0 0.785398" actuatorfrcrange="-2 2" damping="0.5"/>
                                              </body>
                                            </body>
                                          </body>
                                        </body>
                                      </body>
                                    </body>
                                  </body>
                                  <body name="hand_right_grasping_frame" pos="0.13 0.02 0">
                                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                                  </body>
                                </body>
                                <body name="hand_right_safety_box" pos="0.1 0.02 0.02">
                                  <inertial pos="0 0 0" mass="0.0001" diaginertia="0.0001 0.0001 0.0001"/>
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
        </body>
        <body name="torso_fixed_column_link" pos="-0.062 0 0.195">
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-06 1e-06 1e-06"/>
        </body>
      </body>
      <body name="base_cover_link" pos="0 0 0.13">
        <inertial pos="0.22414 2e-05 0.04681" quat="0.000495314 0.706824 -0.000442171 0.707389" mass="0.25821" diaginertia="0.000384971 0.000283351 0.000237192"/>
      </body>
      <body name="rgbd_laser_link" pos="-0.9 0 0">
        <inertial pos="0 0 0" mass="0.0001" diaginertia="0.0001 0.0001 0.0001"/>
      </body>
    </body>
  </worldbody>
</mujoco>
