<!-- human: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 human_description/human.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="human_36dof_ISB_model">
  <compiler angle="radian"/>

  <worldbody>
    <body name="middle_pelvis">
      <inertial pos="0.03 -0.025 -0.001" quat="0.53385 0.0465807 0.0719616 0.841223" mass="10.65" diaginertia="0.101466 0.0874243 0.0791794"/>
      <body name="left_upperleg_virtual" pos="0.023 -0.1 -0.082">
        <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
        <joint name="left_hip_Z" range="-1.0472 3.14159" actuatorfrcrange="-185 185"/>
        <body name="left_upperleg_virtual_2">
          <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
          <joint name="left_hip_X" range="-1.0472 1.57079" actuatorfrcrange="-120 120" axis="1 0 0"/>
          <body name="left_upperleg">
            <inertial pos="-0.018 -0.188 0.014" quat="0.429215 0.503706 -0.530804 0.529435" mass="9.22" diaginertia="0.160997 0.150207 0.0387466"/>
            <joint name="left_hip_Y" range="-1.57079 1.0472" actuatorfrcrange="-60 60" axis="0 -1 0"/>
            <body name="left_lowerleg" pos="0 -0.439 0">
              <inertial pos="-0.021 -0.181 0.003" quat="0.657668 0.64064 -0.267341 0.292544" mass="3.6" diaginertia="0.0550756 0.0544335 0.00689093"/>
              <joint name="left_knee_Z" range="0 3.14159" actuatorfrcrange="-130 130" axis="0 0 -1"/>
              <body name="left_foot_virtual" pos="0 -0.44 0">
                <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                <joint name="left_ankle_Z" range="-1.57079 0.785397" actuatorfrcrange="-126 126"/>
                <body name="left_foot">
                  <inertial pos="0.068 -0.027 0.005" quat="0.575497 0.497312 0.471401 0.446391" mass="0.9" diaginertia="0.00392671 0.00364814 0.000725153"/>
                  <joint name="left_ankle_X" range="-0.523598 0.785398" actuatorfrcrange="-20 20" axis="-1 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="middle_abdomen_virtual">
        <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
        <joint name="middle_lumbar_Z" range="-0.785398 3.14159" actuatorfrcrange="-190 190" axis="0 0 -1"/>
        <body name="middle_abdomen">
          <inertial pos="-0.008 0.1 0" quat="0.66319 0.66311 0.267031 0.221719" mass="12.25" diaginertia="0.0610952 0.0475739 0.0211709"/>
          <joint name="middle_lumbar_X" range="-0.785398 0.785398" actuatorfrcrange="-160 160" axis="1 0 0"/>
          <body name="middle_thorax_virtual" pos="0 0.223 0">
            <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
            <joint name="middle_thoracic_Z" range="-0.392699 1.0472" actuatorfrcrange="-190 190" axis="0 0 -1"/>
            <body name="middle_thorax_virtual_2">
              <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
              <joint name="middle_thoracic_X" range="-1.0472 1.0472" actuatorfrcrange="-190 190" axis="1 0 0"/>
              <body name="middle_thorax">
                <inertial pos="-0.009 0.127 -0.001" quat="0.663243 0.663087 0.267085 0.221563" mass="11.97" diaginertia="0.0753822 0.0587049 0.0261229"/>
                <joint name="middle_thoracic_Y" range="-1.0472 1.0472" actuatorfrcrange="-185 185" axis="0 1 0"/>
                <body name="middle_head_virtual" pos="0 0.25 0">
                  <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                  <joint name="middle_cervical_Z" range="-1.5708 1.5708" actuatorfrcrange="-100 100" axis="0 0 -1"/>
                  <body name="middle_head_virtual_2">
                    <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                    <joint name="middle_cervical_X" range="-1.5708 1.5708" actuatorfrcrange="-100 100" axis="1 0 0"/>
                    <body name="middle_head">
                      <inertial pos="-0.015 0.131 0" quat="0.545411 0.422514 -0.559791 0.458958" mass="5.03" diaginertia="0.0304722 0.0273908 0.016957"/>
                      <joint name="middle_cervical_Y" range="-1.5708 1.5708" actuatorfrcrange="-100 100" axis="0 1 0"/>
                    </body>
                  </body>
                </body>
                <body name="left_clavicle" pos="0 0.176 0">
                  <inertial pos="-0.011096 0.00637 0.05417" quat="0.406238 0.16184 -0.0202778 0.899093" mass="0.156" diaginertia="0.000279433 0.000249735 2.96985e-05"/>
                  <joint name="left_clavicle_joint_X" range="-0.349066 1.0472" actuatorfrcrange="-100 100" axis="1 0 0"/>
                  <body name="left_upperarm_virtual" pos="0.008 -0.075 -0.21">
                    <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                    <joint name="left_shoulder_Z" range="-3.14159 3.14159" actuatorfrcrange="-92 92"/>
                    <body name="left_upperarm_virtual_2">
                      <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                      <joint name="left_shoulder_X" range="-1.0472 3.14159" actuatorfrcrange="-71 71" axis="1 0 0"/>
                      <body name="left_upperarm">
                        <inertial pos="0.005 -0.125 -0.007" quat="0.569092 0.586346 -0.393313 0.421471" mass="1.8" diaginertia="0.014122 0.013041 0.00265699"/>
                        <joint name="left_shoulder_Y" range="-1.5708 3.14159" actuatorfrcrange="-52 52" axis="0 -1 0"/>
                        <body name="left_lowerarm_virtual" pos="0 -0.276 0">
                          <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                          <joint name="left_elbow_Z" range="0 2.61799" actuatorfrcrange="-77 77"/>
                          <body name="left_lowerarm">
                            <inertial pos="0.003 -0.12 0.004" quat="0.669218 0.742445 -0.0175831 0.0247926" mass="1.28" diaginertia="0.00825306 0.00773758 0.00119937"/>
                            <joint name="left_elbow_Y" range="-0.349066 3.14159" actuatorfrcrange="-15 15" axis="0 -1 0"/>
                            <body name="left_hand_virtual" pos="0 -0.287 0">
                              <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                              <joint name="left_wrist_Z" range="-1.5708 1.5708" actuatorfrcrange="-185 185"/>
                              <body name="left_hand">
                                <inertial pos="0.015 -0.153 0.014" quat="0.607313 0.782875 -0.00351122 0.135152" mass="0.45" diaginertia="0.0057764 0.00480496 0.00185864"/>
                                <joint name="left_wrist_X" range="-0.785398 0.785398" actuatorfrcrange="-100 100" axis="1 0 0"/>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
                <body name="right_clavicle" pos="0 0.176 0">
                  <inertial pos="-0.011096 0.00637 0.05417" quat="0.406238 0.16184 -0.0202778 0.899093" mass="0.156" diaginertia="0.000279433 0.000249735 2.96985e-05"/>
                  <joint name="right_clavicle_joint_X" range="-0.349066 1.0472" actuatorfrcrange="-100 100" axis="-1 0 0"/>
                  <body name="right_upperarm_virtual" pos="0.008 -0.075 0.21">
                    <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                    <joint name="right_shoulder_Z" range="-3.14159 3.14159" actuatorfrcrange="-92 92"/>
                    <body name="right_upperarm_virtual_2">
                      <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                      <joint name="right_shoulder_X" range="-1.0472 3.14159" actuatorfrcrange="-71 71" axis="-1 0 0"/>
                      <body name="right_upperarm">
                        <inertial pos="0.005 -0.125 -0.007" quat="0.569092 0.586346 -0.393313 0.421471" mass="1.8" diaginertia="0.014122 0.013041 0.00265699"/>
                        <joint name="right_shoulder_Y" range="-1.5708 3.14159" actuatorfrcrange="-52 52" axis="0 1 0"/>
                        <body name="right_lowerarm_virtual" pos="0 -0.276 0">
                          <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                          <joint name="right_elbow_Z" range="0 2.61799" actuatorfrcrange="-77 77"/>
                          <body name="right_lowerarm">
                            <inertial pos="0.003 -0.12 0.004" quat="0.669218 0.742445 -0.0175831 0.0247926" mass="1.28" diaginertia="0.00825306 0.00773758 0.00119937"/>
                            <joint name="right_elbow_Y" range="-0.349066 3.14159" actuatorfrcrange="-15 15" axis="0 1 0"/>
                            <body name="right_hand_virtual" pos="0 -0.287 0">
                              <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                              <joint name="right_wrist_Z" range="-1.5708 1.5708" actuatorfrcrange="-100 100"/>
                              <body name="right_hand">
                                <inertial pos="0.015 -0.153 0.014" quat="0.607313 0.782875 -0.00351122 0.135152" mass="0.45" diaginertia="0.0057764 0.00480496 0.00185864"/>
                                <joint name="right_wrist_X" range="-0.785398 0.785398" actuatorfrcrange="-100 100" axis="-1 0 0"/>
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
      <body name="right_upperleg_virtual" pos="0.023 -0.1 0.082">
        <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
        <joint name="right_hip_Z" range="-1.0472 3.14159" actuatorfrcrange="-185 185"/>
        <body name="right_upperleg_virtual_2">
          <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
          <joint name="right_hip_X" range="-1.0472 1.57079" actuatorfrcrange="-120 120" axis="-1 0 0"/>
          <body name="right_upperleg">
            <inertial pos="-0.018 -0.188 0.014" quat="0.429215 0.503706 -0.530804 0.529435" mass="9.22" diaginertia="0.160997 0.150207 0.0387466"/>
            <joint name="right_hip_Y" range="-1.57079 1.0472" actuatorfrcrange="-60 60" axis="0 1 0"/>
            <body name="right_lowerleg" pos="0 -0.439 0">
              <inertial pos="-0.021 -0.181 0.003" quat="0.657668 0.64064 -0.267341 0.292544" mass="3.6" diaginertia="0.0550756 0.0544335 0.00689093"/>
              <joint name="right_knee_Z" range="0 3.14159" actuatorfrcrange="-130 130" axis="0 0 -1"/>
              <body name="right_foot_virtual" pos="0 -0.44 0">
                <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                <joint name="right_ankle_Z" range="-1.57079 0.785397" actuatorfrcrange="-126 126"/>
                <body name="right_foot">
                  <inertial pos="0.068 -0.027 0.005" quat="0.575497 0.497312 0.471401 0.446391" mass="0.9" diaginertia="0.00392671 0.00364814 0.000725153"/>
                  <joint name="right_ankle_X" range="-0.523598 0.785398" actuatorfrcrange="-20 20" axis="1 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
