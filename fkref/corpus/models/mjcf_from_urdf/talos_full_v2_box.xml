<!-- talos_full_v2_box: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 talos_data/talos_full_v2_box.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="talos">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_link">
      <inertial pos="-0.0570942 0.00153054 -0.0762521" quat="0.528705 0.532893 -0.46798 0.466359" mass="15.3628" diaginertia="0.23241 0.200537 0.0841093"/>
      <body name="torso_1_link" pos="0 0 0.0722">
        <inertial pos="0.00078223 3.528e-05 -0.0178246" quat="0.703743 0.704233 0.0663455 -0.0663281" mass="2.29466" diaginertia="0.00639091 0.00622386 0.00410256"/>
        <joint name="torso_1_joint" range="-1.25664 1.25664" actuatorfrcrange="-200 200" damping="1" frictionloss="1"/>
        <body name="torso_2_link">
          <inertial pos="-0.0463563 -0.00099023 0.145281" quat="0.704012 0.708466 0.0365338 -0.0333025" mass="16.974" diaginertia="0.444937 0.320809 0.299853"/>
          <joint name="torso_2_joint" range="-0.226893 0.733038" actuatorfrcrange="-200 200" damping="1" frictionloss="1" axis="0 1 0"/>
          <body name="imu_link" pos="0.04925 0 0.078" quat="0 0.707107 0.707107 0">
            <inertial pos="0 0 0" mass="0.01" diaginertia="1e-06 1e-06 1e-06"/>
          </body>
          <body name="head_1_link" pos="0.02 0 0.321">
            <inertial pos="-0.00157211 -0.00157919 0.0217577" quat="0.679576 0.71147 -0.126684 0.126246" mass="0.73746" diaginertia="0.0022809 0.00202202 0.00110971"/>
            <joint name="head_1_joint" range="-0.20944 0.785398" actuatorfrcrange="-8 8" damping="0.5" frictionloss="1" axis="0 1 0"/>
            <body name="head_2_link">
              <inertial pos="0.0100266 5.218e-05 0.141361" quat="0.759066 -0.0244883 -0.0319282 0.64977" mass="1.44395" diaginertia="0.0109589 0.0108778 0.00568338"/>
              <joint name="head_2_joint" range="-1.309 1.309" actuatorfrcrange="-4 4" damping="0.5" frictionloss="1"/>
              <body name="rgbd_link" pos="0.066 0 0.1982">
                <inertial pos="0 0 0" quat="0.710633 0.703562 8.88276e-06 8.79437e-06" mass="0.01" diaginertia="3e-05 3e-05 2e-06"/>
                <body name="rgbd_optical_frame" quat="0.5 -0.5 0.5 -0.5">
                  <inertial pos="0 0 0" mass="0.01" diaginertia="0 0 0"/>
                </body>
                <body name="rgbd_depth_frame" pos="0 0.03751 0">
                  <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  <body name="rgbd_depth_optical_frame" quat="0.5 -0.5 0.5 -0.5">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                </body>
                <body name="rgbd_rgb_frame" pos="0 0.01251 0">
                  <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  <body name="rgbd_rgb_optical_frame" quat="0.5 -0.5 0.5 -0.5">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
          <body name="arm_left_1_link" pos="0 0.1575 0.232">
            <inertial pos="-0.0002762 0.100602 0.0443742" quat="0.509187 0.520076 -0.492016 0.477671" mass="2.71457" diaginertia="0.0135919 0.012374 0.00418528"/>
            <joint name="arm_left_1_joint" range="-1.5708 0.785398" actuatorfrcrange="-100 100" damping="1" frictionloss="1"/>
            <body name="arm_left_2_link" pos="0.00493 0.1365 0.04673">
              <inertial pos="0.0143883 0.00092938 -0.0868427" quat="0.981914 0.00964503 0.164999 0.0923476" mass="2.42509" diaginertia="0.0140925 0.0138001 0.00368288"/>
              <joint name="arm_left_2_joint" range="0.00872665 2.87107" actuatorfrcrange="-100 100" damping="1" frictionloss="1" axis="1 0 0"/>
              <body name="arm_left_3_link">
                <inertial pos="0.0136084 0.0124162 -0.2499" quat="0.991718 0.0691072 -0.105592 -0.0238846" mass="2.20874" diaginertia="0.00735601 0.00699198 0.0036592"/>
                <joint name="arm_left_3_joint" range="-2.42601 2.42601" actuatorfrcrange="-70 70" damping="1" frictionloss="1"/>
                <body name="arm_left_4_link" pos="0.02 0 -0.273">
                  <inertial pos="-0.00742138 -0.0213895 -0.0331266" quat="0.714033 0.164017 0.00140055 0.680627" mass="0.877346" diaginertia="0.00285737 0.00258973 0.00103103"/>
                  <joint name="arm_left_4_joint" range="-2.23402 0.00349066" actuatorfrcrange="-70 70" damping="1" frictionloss="1" axis="0 1 0"/>
                  <body name="arm_left_5_link" pos="-0.02 0 -0.2643">
                    <inertial pos="-6e-05 0.003262 0.079625" quat="0.711712 -0.019748 0.0131536 0.70207" mass="1.87792" diaginertia="0.004373 0.003495 0.002278"/>
                    <joint name="arm_left_5_joint" range="-2.51327 2.51327" actuatorfrcrange="-20 20" damping="1" frictionloss="1"/>
                    <body name="arm_left_6_link">
                      <inertial pos="2.1e-05 -0.001965 -0.000591" quat="0.0104356 0.706678 0.0122672 0.707352" mass="0.40931" diaginertia="0.000154 0.000141 0.000107"/>
                      <joint name="arm_left_6_joint" range="-1.37008 1.37008" actuatorfrcrange="-8 8" damping="1" frictionloss="1" axis="1 0 0"/>
                      <body name="arm_left_7_link">
                        <inertial pos="0.007525 0.001378 -0.02463" quat="0.99184 -0.126901 -0.00606987 -0.0106558" mass="0.308441" diaginertia="0.000309 0.000222 0.000172"/>
                        <joint name="arm_left_7_joint" range="-0.680678 0.680678" actuatorfrcrange="-8 8" damping="1" frictionloss="1" axis="0 1 0"/>
                        <body name="wrist_left_ft_link" pos="0 0 -0.051" quat="-0.707107 0 0 -0.707107">
                          <inertial pos="-0.001001 0.000995 -0.008108" quat="0.287748 0.635418 -0.278951 0.660024" mass="0.095" diaginertia="1.9e-05 1.2e-05 1e-05"/>
                          <body name="wrist_left_ft_tool_link" pos="0 0 -0.012725" quat="-0.707107 0 0 0.707107">
                            <inertial pos="0 0 0" mass="0.001" diaginertia="0 0 0"/>
                            <body name="gripper_left_base_link" pos="0 0 -0.02875">
                              <inertial pos="2.8e-05 0.005394 -0.023654" quat="0.0765823 0.687518 0.0261666 0.721643" mass="0.637534" diaginertia="0.00086 0.000667 0.000584"/>
                              <body name="gripper_left_motor_double_link" pos="0 0.02025 -0.03">
                                <inertial pos="0.019654 0.018572 -0.011998" quat="0.434706 0.588708 -0.0217956 0.68116" mass="0.134356" diaginertia="0.000272 0.000221 8e-05"/>
                                <joint name="gripper_left_joint" range="-0.959931 0" actuatorfrcrange="-1 1" damping="1" frictionloss="1" axis="1 0 0"/>
                              </body>
                              <body name="gripper_left_inner_double_link" pos="0 0.00525 -0.05598">
                                <inertial pos="-0.013283 0.036852 -0.023153" quat="0.312568 0.633813 0.365244 0.605953" mass="0.087986" diaginertia="0.000144 8.89999e-05 7.4e-05"/>
                                <joint name="gripper_left_inner_double_joint" range="-1.0472 0" actuatorfrcrange="-100 100" axis="1 0 0"/>
                                <body name="gripper_left_fingertip_1_link" pos="0.032 0.04589 -0.06553">
                                  <inertial pos="0 0.004604 -0.002537" quat="0.70316 -0.074603 0.074603 0.70316" mass="0.026301" diaginertia="8.99999e-06 8e-06 2e-06"/>
                                  <joint name="gripper_left_fingertip_1_joint" range="0 1.0472" actuatorfrcrange="-100 100" axis="1 0 0"/>
                                </body>
                                <body name="gripper_left_fingertip_2_link" pos="-0.032 0.04589 -0.06553">
                                  <inertial pos="0 0.004604 -0.002537" quat="0.70316 -0.074603 0.074603 0.70316" mass="0.026301" diaginertia="8.99999e-06 8e-06 2e-06"/>
                                  <joint name="gripper_left_fingertip_2_joint" range="0 1.0472" actuatorfrcrange="-100 100" axis="1 0 0"/>
                                </body>
                              </body>
                              <body name="gripper_left_motor_single_link" pos="0 -0.02025 -0.03">
                                <inertial pos="0.025237 -0.011231 -0.008158" quat="-0.429079 0.588757 0.0530926 0.682962" mass="0.107923" diaginertia="0.000171 0.000142 5.1e-05"/>
                                <joint name="gripper_left_motor_single_joint" range="0 1.0472" actuatorfrcrange="-100 100" axis="1 0 0"/>
                              </body>
                              <body name="gripper_left_inner_single_link" pos="0 -0.00525 -0.05598">
                                <inertial pos="0 -0.034565 -0.021412" quat="0.672196 -0.216723 0.212111 0.67542" mass="0.047177" diaginertia="4.3e-05 4.2e-05 1.1e-05"/>
                                <joint name="gripper_left_inner_single_joint" range="0 1.0472" actuatorfrcrange="-100 100" axis="1 0 0"/>
                                <body name="gripper_left_fingertip_3_link" pos="0 -0.04589 -0.06553" quat="0 0 0 1">
                                  <inertial pos="0 0.004604 -0.002537" quat="0.70316 -0.074603 0.074603 0.70316" mass="0.026301" diaginertia="8.99999e-06 8e-06 2e-06"/>
                                  <joint name="gripper_left_fingertip_3_joint" range="0 1.0472" actuatorfrcrange="-100 100" axis="1 0 0"/>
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
          <body name="arm_right_1_link" pos="0 -0.1575 0.232">
            <inertial pos="-0.0002762 -0.100602 0.0443742" quat="0.520076 0.509187 -0.477671 0.492016" mass="2.71457" diaginertia="0.0135919 0.012374 0.00418528"/>
            <joint name="arm_right_1_joint" range="-0.785398 1.5708" actuatorfrcrange="-100 100" damping="1" frictionloss="1"/>
            <body name="arm_right_2_link" pos="0.00493 -0.1365 0.04673">
              <inertial pos="0.0143883 -0.00092938 -0.0868427" quat="0.981914 -0.00964503 0.164999 -0.0923476" mass="2.42509" diaginertia="0.0140925 0.0138001 0.00368288"/>
              <joint name="arm_right_2_joint" range="-2.87107 -0.00872665" actuatorfrcrange="-100 100" damping="1" frictionloss="1" axis="1 0 0"/>
              <body name="arm_right_3_link">
                <inertial pos="0.0136084 -0.0124162 -0.2499" quat="0.991718 -0.0691072 -0.105592 0.0238846" mass="2.20874" diaginertia="0.00735601 0.00699198 0.0036592"/>
                <joint name="arm_right_3_joint" range="-2.42601 2.42601" actuatorfrcrange="-70 70" damping="1" frictionloss="1"/>
                <body name="arm_right_4_link" pos="0.02 0 -0.273">
                  <inertial pos="-0.00742138 0.0213895 -0.0331266" quat="0.680627 0.00140055 0.164017 0.714033" mass="0.877346" diaginertia="0.00285737 0.00258973 0.00103103"/>
                  <joint name="arm_right_4_joint" range="-2.23402 0.00349066" actuatorfrcrange="-70 70" damping="1" frictionloss="1" axis="0 1 0"/>
                  <body name="arm_right_5_link" pos="-0.02 0 -0.2643">
                    <inertial pos="-6e-05 -0.003262 0.079625" quat="0.70207 0.0131536 -0.019748 0.711712" mass="1.87792" diaginertia="0.004373 0.003495 0.002278"/>
                    <joint name="arm_right_5_joint" range="-2.51327 2.51327" actuatorfrcrange="-20 20" damping="1" frictionloss="1"/>
                    <body name="arm_right_6_link">
                      <inertial pos="2.1e-05 0.001965 -0.000591" quat="-0.0104356 0.706678 -0.0122672 0.707352" mass="0.40931" diaginertia="0.000154 0.000141 0.000107"/>
                      <joint name="arm_right_6_joint" range="-1.37008 1.37008" actuatorfrcrange="-8 8" damping="1" frictionloss="1" axis="1 0 0"/>
                      <body name="arm_right_7_link">
                        <inertial pos="0.007525 -0.001378 -0.02463" quat="0.99184 0.126901 -0.00606987 0.0106558" mass="0.308441" diaginertia="0.000309 0.000222 0.000172"/>
                        <joint name="arm_right_7_joint" range="-0.680678 0.680678" actuatorfrcrange="-8 8" damping="1" frictionloss="1" axis="0 1 0"/>
                        <body name="wrist_right_ft_link" pos="0 0 -0.051" quat="0.707107 0 0 -0.707107">
                          <inertial pos="-0.001001 0.000995 -0.008108" quat="0.287748 0.635418 -0.278951 0.660024" mass="0.095" diaginertia="1.9e-05 1.2e-05 1e-05"/>
                          <body name="wrist_right_ft_tool_link" pos="0 0 -0.012725" quat="0.707107 0 0 -0.707107">
                            <inertial pos="0 0 0" mass="0.001" diaginertia="0 0 0"/>
                            <body name="gripper_right_base_link" pos="0 0 -0.02875">
                              <inertial pos="2.8e-05 0.005394 -0.023654" quat="0.0765823 0.687518 0.0261666 0.721643" mass="0.637534" diaginertia="0.00086 0.000667 0.000584"/>
                              <body name="gripper_right_motor_double_link" pos="0 0.02025 -0.03">
                                <inertial pos="0.019654 0.018572 -0.011998" quat="0.434706 0.588708 -0.0217956 0.68116" mass="0.134356" diaginertia="0.000272 0.000221 8e-05"/>
                                <joint name="gripper_right_joint" range="-0.959931 0" actuatorfrcrange="-1 1" damping="1" frictionloss="1" axis="1 0 0"/>
                              </body>
                              <body name="gripper_right_inner_double_link" pos="0 0.00525 -0.05598">
                                <inertial pos="-0.013283 0.036852 -0.023153" quat="0.312568 0.633813 0.365244 0.605953" mass="0.087986" diaginertia="0.000144 8.89999e-05 7.4e-05"/>
                                <joint name="gripper_right_inner_double_joint" range="-1.0472 0" actuatorfrcrange="-100 100" axis="1 0 0"/>
                                <body name="gripper_right_fingertip_1_link" pos="0.032 0.04589 -0.06553">
                                  <inertial pos="0 0.004604 -0.002537" quat="0.70316 -0.074603 0.074603 0.70316" mass="0.026301" diaginertia="8.99999e-06 8e-06 2e-06"/>
                                  <joint name="gripper_right_fingertip_1_joint" range="0 1.0472" actuatorfrcrange="-100 100" axis="1 0 0"/>
                                </body>
                                <body name="gripper_right_fingertip_2_link" pos="-0.032 0.04589 -0.06553">
                                  <inertial pos="0 0.004604 -0.002537" quat="0.70316 -0.074603 0.074603 0.70316" mass="0.026301" diaginertia="8.99999e-06 8e-06 2e-06"/>
                                  <joint name="gripper_right_fingertip_2_joint" range="0 1.0472" actuatorfrcrange="-100 100" axis="1 0 0"/>
                                </body>
                              </body>
                              <body name="gripper_right_motor_single_link" pos="0 -0.02025 -0.03">
                                <inertial pos="0.025237 -0.011231 -0.008158" quat="-0.429079 0.588757 0.0530926 0.682962" mass="0.107923" diaginertia="0.000171 0.000142 5.1e-05"/>
                                <joint name="gripper_right_motor_single_joint" range="0 1.0472" actuatorfrcrange="-100 100" axis="1 0 0"/>
                              </body>
                              <body name="gripper_right_inner_single_link" pos="0 -0.00525 -0.05598">
                                <inertial pos="0 -0.034565 -0.021412" quat="0.672196 -0.216723 0.212111 0.67542" mass="0.047177" diaginertia="4.3e-05 4.2e-05 1.1e-05"/>
                                <joint name="gripper_right_inner_single_joint" range="0 1.0472" actuatorfrcrange="-100 100" axis="1 0 0"/>
                                <body name="gripper_right_fingertip_3_link" pos="0 -0.04589 -0.06553" quat="0 0 0 1">
                                  <inertial pos="0 0.004604 -0.002537" quat="0.70316 -0.074603 0.074603 0.70316" mass="0.026301" diaginertia="8.99999e-06 8e-06 2e-06"/>
                                  <joint name="gripper_right_fingertip_3_joint" range="0 1.0472" actuatorfrcrange="-100 100" axis="1 0 0"/>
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
      </body>
      <body name="leg_left_1_link" pos="-0.02 0.085 -0.27105">
        <inertial pos="0.0224787 0.00106736 0.0313066" quat="0.644765 -0.231551 -0.227865 0.69191" mass="1.84559" diaginertia="0.00849624 0.00642969 0.00372078"/>
        <joint name="leg_left_1_joint" range="-0.349066 1.5708" actuatorfrcrange="-100 100"/>
        <body name="leg_left_2_link">
          <inertial pos="-0.00704703 0.0259266 0.00273385" quat="0.712294 0.701399 -0.0047233 -0.0255805" mass="1.49095" diaginertia="0.00497732 0.00474343 0.00189918"/>
          <joint name="leg_left_2_joint" range="-0.5236 0.5236" actuatorfrcrange="-160 160" axis="1 0 0"/>
          <body name="leg_left_3_link">
            <inertial pos="0.0058523 0.0636967 -0.183396" quat="0.995121 -0.0974306 -0.00559015 0.0145097" mass="6.23987" diaginertia="0.153409 0.140791 0.0256712"/>
            <joint name="leg_left_3_joint" range="-2.095 0.7" actuatorfrcrange="-160 160" axis="0 1 0"/>
            <body name="leg_left_4_link" pos="0 0 -0.38">
              <inertial pos="0.0131772 0.0291751 -0.115946" quat="0.999357 0.00773676 -0.0135107 0.0322952" mass="3.75995" diaginertia="0.0429266 0.0359662 0.013621"/>
              <joint name="leg_left_4_joint" range="0 2.618" actuatorfrcrange="-300 300" axis="0 1 0"/>
              <body name="leg_left_5_link" pos="0 0 -0.325">
                <inertial pos="-0.0140084 0.0418006 0.0382019" quat="0.94386 -0.249123 0.00319492 0.216924" mass="1.29096" diaginertia="0.0118206 0.010046 0.00352112"/>
                <joint name="leg_left_5_joint" range="-1.27 0.68" actuatorfrcrange="-160 160" axis="0 1 0"/>
                <body name="leg_left_6_link">
                  <inertial pos="-0.0203467 -0.00051514 -0.0598743" quat="0.337147 0.614023 0.622276 0.3494" mass="1.59777" diaginertia="0.00743226 0.00621787 0.00367984"/>
                  <joint name="leg_left_6_joint" range="-0.5236 0.5236" actuatorfrcrange="-100 100" axis="1 0 0"/>
                  <body name="left_sole_link" pos="0 0 -0.107">
                    <inertial pos="0 0 0" mass="0.01" diaginertia="0.0001 0.0001 0.0001"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="leg_right_1_link" pos="-0.02 -0.085 -0.27105">
        <inertial pos="0.0224787 -0.00106736 0.0313066" quat="0.69191 -0.227865 -0.231551 0.644765" mass="1.84559" diaginertia="0.00849624 0.00642969 0.00372078"/>
        <joint name="leg_right_1_joint" range="-1.5708 0.349066" actuatorfrcrange="-100 100"/>
        <body name="leg_right_2_link">
          <inertial pos="-0.00704703 -0.0259266 0.00273385" quat="0.701399 0.712294 0.0255805 0.0047233" mass="1.49095" diaginertia="0.00497732 0.00474343 0.00189918"/>
          <joint name="leg_right_2_joint" range="-0.5236 0.5236" actuatorfrcrange="-160 160" axis="1 0 0"/>
          <body name="leg_right_3_link">
            <inertial pos="0.0058523 -0.0636967 -0.183396" quat="0.995121 0.0974306 -0.00559015 -0.0145097" mass="6.23987" diaginertia="0.153409 0.140791 0.0256712"/>
            <joint name="leg_right_3_joint" range="-2.095 0.7" actuatorfrcrange="-160 160" axis="0 1 0"/>
            <body name="leg_right_4_link" pos="0 0 -0.38">
              <inertial pos="0.0131772 -0.0291751 -0.115946" quat="0.999357 -0.00773676 -0.0135107 -0.0322952" mass="3.75995" diaginertia="0.0429266 0.0359662 0.013621"/>
              <joint name="leg_right_4_joint" range="0 2.618" actuatorfrcrange="-300 300" axis="0 1 0"/>
              <body name="leg_right_5_link" pos="0 0 -0.325">
                <inertial pos="-0.0140084 -0.0418006 0.0382019" quat="0.94386 0.249123 0.00319492 -0.216924" mass="1.29096" diaginertia="0.0118206 0.010046 0.00352112"/>
                <joint name="leg_right_5_joint" range="-1.27 0.68" actuatorfrcrange="-160 160" axis="0 1 0"/>
                <body name="leg_right_6_link">
                  <inertial pos="-0.0203467 0.00051514 -0.0598743" quat="0.3494 0.622276 0.614023 0.337147" mass="1.59777" diaginertia="0.00743226 0.00621787 0.00367984"/>
                  <joint name="leg_right_6_joint" range="-0.5236 0.5236" actuatorfrcrange="-100 100" axis="1 0 0"/>
                  <body name="right_sole_link" pos="0 0 -0.107">
                    <inertial pos="0 0 0" mass="0.01" diaginertia="0.0001 0.0001 0.0001"/>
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
    <joint joint1="gripper_left_inner_double_joint" joint2="gripper_left_joint"/>
    <joint joint1="gripper_left_fingertip_1_joint" joint2="gripper_left_joint" polycoef="0 -1 0 0 0"/>
    <joint joint1="gripper_left_fingertip_2_joint" joint2="gripper_left_joint" polycoef="0 -1 0 0 0"/>
    <joint joint1="gripper_left_motor_single_joint" joint2="gripper_left_joint" polycoef="0 -1 0 0 0"/>
    <joint joint1="gripper_left_inner_single_joint" joint2="gripper_left_joint" polycoef="0 -1 0 0 0"/>
    <joint joint1="gripper_left_fingertip_3_joint" joint2="gripper_left_joint" polycoef="0 -1 0 0 0"/>
    <joint joint1="gripper_right_inner_double_joint" joint2="gripper_right_joint"/>
    <joint joint1="gripper_right_fingertip_1_joint" joint2="gripper_right_joint" polycoef="0 -1 0 0 0"/>
    <joint joint1="gripper_right_fingertip_2_joint" joint2="gripper_right_joint" polycoef="0 -1 0 0 0"/>
    <joint joint1="gripper_right_motor_single_joint" joint2="gripper_right_joint" polycoef="0 -1 0 0 0"/>
    <joint joint1="gripper_right_inner_single_joint" joint2="gripper_right_joint" polycoef="0 -1 0 0 0"/>
    <joint joint1="gripper_right_fingertip_3_joint" joint2="gripper_right_joint" polycoef="0 -1 0 0 0"/>
  </equality>
</mujoco>
