<!-- icub: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 icub_description/icub.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="iCub">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_link">
      <inertial pos="0 0 0" quat="0.704556 0.540625 -0.060003 0.455768" mass="1e-06" diaginertia="2e-06 1e-06 1e-06"/>
      <body name="root_link">
        <inertial pos="0 0 0" mass="4.72" diaginertia="0 0 0"/>
        <body name="l_hip_1" pos="0 -0.0681 -0.1199" quat="9.38184e-07 0.707108 9.38187e-07 -0.707105">
          <inertial pos="0 -0.0782 0" quat="0.507601 0.510924 -0.484063 0.496972" mass="0.754" diaginertia="0.000510385 0.000471055 0.00034643"/>
          <joint name="l_hip_pitch" range="-0.767945 2.30383" actuatorfrcrange="-84 84" damping="1" axis="0 -1 0"/>
          <body name="l_hip_2" quat="9.38184e-07 0.707108 -9.38187e-07 0.707105">
            <inertial pos="0 0 0.03045" quat="0.70681 -0.0143403 -0.0142403 0.707115" mass="0.526" diaginertia="0.000738049 0.000562021 0.000293681"/>
            <joint name="l_hip_roll" range="-2.07694 0.296706" actuatorfrcrange="-84 84" damping="1" axis="1 0 0"/>
            <body name="l_hip_3" pos="0 0 0.0665">
              <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
              <body name="l_upper_leg" pos="0 0 -0.0665" quat="0.707105 -0.707108 0 0">
                <inertial pos="0.00144 -0.15943 -0.00039" quat="0.709071 0.704685 -0.021254 0.0136493" mass="2.175" diaginertia="0.0075919 0.00755397 0.00142207"/>
                <joint name="l_hip_yaw" range="-1.37881 1.37881" actuatorfrcrange="-40 40" damping="1" axis="0 1 0"/>
                <body name="l_lower_leg" pos="0 -0.2236 0" quat="9.38184e-07 0.707105 0.707108 9.38187e-07">
                  <inertial pos="-0.1071 0.00182 0.00211" quat="0.486859 0.485837 0.504162 0.522256" mass="1.264" diaginertia="0.00446057 0.00420882 0.000987755"/>
                  <joint name="l_knee" range="-2.18166 0.401426" actuatorfrcrange="-30 30" damping="1" axis="0 0 -1"/>
                  <body name="l_ankle_1" pos="-0.213 0 0" quat="0.707105 -0.707108 0 0">
                    <inertial pos="-0.0054 0.00163 0.0172" quat="0.673104 -0.0278934 -0.0639134 0.736253" mass="0.746" diaginertia="0.000689358 0.000638138 0.000307391"/>
                    <joint name="l_ankle_pitch" range="-0.733038 0.366519" actuatorfrcrange="-24 24" damping="1" axis="0 -1 0"/>
                    <body name="l_ankle_2" quat="0.707105 0 -0.707108 0">
                      <inertial pos="0.008 0 0.0553" mass="0.2675" diaginertia="1e-12 1e-12 1e-12"/>
                      <joint name="l_ankle_roll" range="-0.418879 0.418879" actuatorfrcrange="-11 11" damping="1" axis="1 0 0"/>
                      <body name="l_foot" pos="0.008 0 0.0553">
                        <inertial pos="0.016069 -0.000613931 -0.0467154" quat="0.686115 -0.154762 -0.151312 0.69455" mass="0.5935" diaginertia="0.00411617 0.00314795 0.00151573"/>
                        <body name="codyco_balancing_world" pos="-0.0263 0 -0.0143" quat="1.32679e-06 1 0 0">
                          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                        </body>
                        <body name="l_foot_dh_frame" pos="-0.0263 0 -0.0143" quat="0.707105 0 0.707108 0">
                          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                        </body>
                        <body name="l_sole" pos="-0.0263 0 -0.0143" quat="1.32679e-06 1 0 0">
                          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="r_hip_1" pos="0 0.0681 -0.1199" quat="0.707105 0 0.707108 0">
          <inertial pos="0 -0.0782 0" mass="0.754" diaginertia="1e-12 1e-12 1e-12"/>
          <joint name="r_hip_pitch" range="-0.767945 2.30383" actuatorfrcrange="-84 84" damping="1" axis="0 1 0"/>
          <body name="r_hip_2" quat="0.707105 0 0.707108 0">
            <inertial pos="0 0 0.03045" mass="0.526" diaginertia="1e-12 1e-12 1e-12"/>
            <joint name="r_hip_roll" range="-2.07694 0.296706" actuatorfrcrange="-84 84" damping="1" axis="-1 0 0"/>
            <body name="r_hip_3" pos="0 0 0.0665">
              <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
              <body name="r_upper_leg" pos="0 0 -0.0665" quat="0.707105 -0.707108 0 0">
                <inertial pos="0.00144 -0.15943 0.00039" mass="2.175" diaginertia="1e-12 1e-12 1e-12"/>
                <joint name="r_hip_yaw" range="-1.37881 1.37881" actuatorfrcrange="-40 40" damping="1" axis="0 -1 0"/>
                <body name="r_lower_leg" pos="0 -0.2236 0" quat="9.38184e-07 0.707105 0.707108 9.38187e-07">
                  <inertial pos="-0.1071 0.00182 -0.00211" mass="1.264" diaginertia="1e-12 1e-12 1e-12"/>
                  <joint name="r_knee" range="-2.18166 0.401426" actuatorfrcrange="-30 30" damping="1" axis="0 0 -1"/>
                  <body name="r_ankle_1" pos="-0.213 0 0" quat="0.707105 0.707108 0 0">
                    <inertial pos="-0.0054 0.00163 -0.0172" mass="0.746" diaginertia="1e-12 1e-12 1e-12"/>
                    <joint name="r_ankle_pitch" range="-0.733038 0.366519" actuatorfrcrange="-24 24" damping="1" axis="0 1 0"/>
                    <body name="r_ankle_2" quat="9.38184e-07 -0.707108 9.38187e-07 0.707105">
                      <inertial pos="0.008 0 0.0553" mass="0.2675" diaginertia="1e-12 1e-12 1e-12"/>
                      <joint name="r_ankle_roll" range="-0.418879 0.418879" actuatorfrcrange="-11 11" damping="1" axis="-1 0 0"/>
                      <body name="r_foot" pos="0.008 0 0.0553">
                        <inertial pos="0.016069 0.000613931 -0.0467154" quat="0.694549 -0.151313 -0.154763 0.686115" mass="0.5935" diaginertia="0.00411617 0.00314794 0.00151573"/>
                        <body name="r_foot_dh_frame" pos="-0.0263 0 -0.0143" quat="0.707105 0 0.707108 0">
                          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                        </body>
                        <body name="r_sole" pos="-0.0263 0 -0.0143" quat="1.32679e-06 1 0 0">
                          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="torso_1" quat="9.38184e-07 0.707108 -9.38187e-07 0.707105">
          <inertial pos="0 0 0" quat="-0.0218277 0.706752 0.021845 0.706787" mass="0.1" diaginertia="0.001236 0.00114364 0.000451763"/>
          <joint name="torso_pitch" range="-0.383972 1.46608" actuatorfrcrange="-36 36" damping="1" axis="0 1 0"/>
          <body name="torso_2" pos="0.032 0 0" quat="0.499998 0.5 -0.500002 -0.5">
            <inertial pos="0 0 0" quat="0.490087 0.509058 0.510721 0.489733" mass="0.1" diaginertia="0.002031 0.00180504 0.00052876"/>
            <joint name="torso_roll" range="-0.680678 0.680678" actuatorfrcrange="-80 80" damping="1" axis="0 1 0"/>
            <body name="chest" pos="0 -0.0055 0" quat="0.499998 -0.5 0.500002 -0.5">
              <inertial pos="0.00222898 0.075 0" quat="0.706371 0.0237219 -0.0232116 0.707063" mass="4.81" diaginertia="0.0817536 0.07472 0.0127563"/>
              <joint name="torso_yaw" range="-1.02974 1.02974" actuatorfrcrange="-80 80" damping="1" axis="0 -1 0"/>
              <body name="chest_skin_frame" pos="0.00231 0.1933 0">
                <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
              </body>
              <body name="l_shoulder_1" pos="0.00525 0.1433 -0.11026" quat="0.560984 0.430459 0.430461 0.560986">
                <inertial pos="-5e-06 0.0187 -0.00119" quat="0.499855 0.500141 -0.500045 0.499958" mass="0.189" diaginertia="5.4862e-05 5.4421e-05 9.33099e-06"/>
                <joint name="l_shoulder_pitch" range="-1.65806 0.0872665" actuatorfrcrange="-84 84" damping="1" axis="0 -1 0"/>
                <body name="l_shoulder_2" quat="0.499998 0.5 -0.500002 -0.5">
                  <inertial pos="9.4e-05 -0.00627 0.0166" quat="0.46836 0.883527 0.00128203 0.0042207" mass="0.179" diaginertia="0.000137205 0.000113192 6.90037e-05"/>
                  <joint name="l_shoulder_roll" range="0 2.80649" actuatorfrcrange="-84 84" damping="1" axis="0 1 0"/>
                  <body name="l_shoulder_3" quat="0.793352 0 0 0.608763">
                    <inertial pos="0.00559398 9.77357e-05 0.0501346" quat="-0.0336595 0.625446 -0.0137325 0.77942" mass="0.156157" diaginertia="6.81205e-05 5.78614e-05 4.74396e-05"/>
                    <joint name="l_shoulder_yaw" range="-0.645772 1.74533" actuatorfrcrange="-34 34" damping="1"/>
                    <body name="l_upper_arm" pos="0.015 0 0.068">
                      <inertial pos="-0.000156 -9.87e-05 0.0298" quat="0.999654 0.0146246 0.00791788 -0.0203784" mass="0.727843" diaginertia="0.000408081 0.000380059 0.00025986"/>
                      <body name="l_elbow_1" pos="0 0 0.08428">
                        <inertial pos="-0.0013 0.00371 -0.00105" quat="0.44155 0.43449 -0.56606 0.543901" mass="0.074" diaginertia="3.007e-05 2.83079e-05 9.22313e-06"/>
                        <joint name="l_elbow" range="0.0959931 1.85005" actuatorfrcrange="-20 20" damping="1" axis="0 1 0"/>
                        <body name="l_forearm" pos="-0.015 0 0" quat="0.499998 0.5 -0.500002 -0.5">
                          <inertial pos="0.000347 0.066 0.00476" quat="0.719795 0.694171 0.000525696 0.00463401" mass="0.525" diaginertia="0.000765426 0.000698761 0.000163844"/>
                          <joint name="l_wrist_prosup" range="-0.872665 0.872665" actuatorfrcrange="-0.45 0.45" damping="1" axis="0 1 0"/>
                          <body name="l_forearm_dh_frame" pos="0 0.1373 0">
                            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                          </body>
                          <body name="l_wrist_1" pos="0 0.1373 0" quat="0.499998 0.5 0.500002 0.5">
                            <inertial pos="0 0 0" mass="0.1" diaginertia="1e-12 1e-12 1e-12"/>
                            <joint name="l_wrist_pitch" range="-1.13446 0.174533" actuatorfrcrange="-0.65 0.65" damping="1" axis="0 1 0"/>
                            <body name="l_hand">
                              <inertial pos="0.07023 -0.00805 -0.007" quat="0.00481988 0.711912 -0.0975594 0.695443" mass="0.213" diaginertia="0.000383028 0.000247503 0.000155142"/>
                              <joint name="l_wrist_yaw" range="-0.436332 0.436332" actuatorfrcrange="-0.65 0.65" damping="1"/>
                              <body name="l_gripper" pos="0.0625 0 -0.016">
                                <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                              </body>
                              <body name="l_hand_dh_frame" pos="0.0625 0 -0.016">
                                <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                      <body name="l_upper_arm_dh_frame" pos="0 0 0.08428" quat="0.707105 -0.707108 0 0">
                        <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
              <body name="neck_1" pos="0.00231 0.1933 0" quat="0.499998 0.5 0.500002 0.5">
                <inertial pos="0 0 0" mass="0.1" diaginertia="1e-12 1e-12 1e-12"/>
                <joint name="neck_pitch" range="-0.698132 0.523599" actuatorfrcrange="-20 20" damping="1" axis="0 1 0"/>
                <body name="neck_2" pos="0.0095 0 0" quat="0.499998 -0.5 0.500002 -0.5">
                  <inertial pos="0 0 0" mass="0.1" diaginertia="1e-12 1e-12 1e-12"/>
                  <joint name="neck_roll" range="-1.22173 1.0472" actuatorfrcrange="-20 20" damping="1" axis="0 -1 0"/>
                  <body name="head" quat="0.499998 -0.5 -0.500002 0.5">
                    <inertial pos="0.0185 -0.1108 0" mass="1.33687" diaginertia="1e-12 1e-12 1e-12"/>
                    <joint name="neck_yaw" range="-0.959931 0.959931" actuatorfrcrange="-20 20" damping="1" axis="0 -1 0"/>
                    <body name="imu_frame" pos="0.0185 -0.1108 0.0066" quat="0.707105 0.707108 0 0">
                      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                    </body>
                  </body>
                </body>
              </body>
              <body name="r_shoulder_1" pos="0.00525 0.1433 0.11026" quat="0.560984 -0.430459 -0.430461 0.560986">
                <inertial pos="5e-06 0.0187 0.00119" quat="0.723695 0.69012 7.70691e-05 7.33504e-05" mass="0.189" diaginertia="0.000123 0.000113201 2.41995e-05"/>
                <joint name="r_shoulder_pitch" range="-1.65806 0.0872665" actuatorfrcrange="-84 84" damping="1" axis="0 1 0"/>
                <body name="r_shoulder_2" quat="0.499998 -0.5 0.500002 -0.5">
                  <inertial pos="-9.4e-05 -0.00627 -0.0166" quat="0.883975 0.467516 -0.00230836 -0.00330981" mass="0.179" diaginertia="0.000137004 0.000113396 6.88999e-05"/>
                  <joint name="r_shoulder_roll" range="0 2.80649" actuatorfrcrange="-84 84" damping="1" axis="0 -1 0"/>
                  <body name="r_shoulder_3" quat="1.05262e-06 0.793352 0.608763 8.07703e-07">
                    <inertial pos="0.00553932 -2.47652e-05 0.0493895" quat="-0.118989 0.653231 -0.0657007 0.744859" mass="0.155" diaginertia="6.72172e-05 4.16073e-05 3.38814e-05"/>
                    <joint name="r_shoulder_yaw" range="-0.645772 1.74533" actuatorfrcrange="-34 34" damping="1" axis="0 0 -1"/>
                    <body name="r_upper_arm" pos="0.015 0 0.068">
                      <inertial pos="-0.00015906 8.28733e-05 0.0298828" quat="0.999654 0.0146246 0.00791788 -0.0203784" mass="0.729" diaginertia="0.000408081 0.000380059 0.00025986"/>
                      <body name="r_elbow_1" pos="0 0 0.08428" quat="1.76038e-12 1.32679e-06 1 1.32679e-06">
                        <inertial pos="0.0013 -0.00371 0.00105" quat="0.439752 0.433034 -0.567189 0.545341" mass="0.074" diaginertia="3.00023e-05 2.83179e-05 9.21982e-06"/>
                        <joint name="r_elbow" range="0.0959931 1.85005" actuatorfrcrange="-20 20" damping="1" axis="0 1 0"/>
                        <body name="r_forearm" pos="0.015 0 0" quat="0.499998 0.5 -0.500002 -0.5">
                          <inertial pos="-0.000347 -0.066 -0.00476" quat="0.718906 0.694989 -0.00497161 0.0118384" mass="0.525" diaginertia="0.00076609 0.00069958 0.000163329"/>
                          <joint name="r_wrist_prosup" range="-0.872665 0.872665" actuatorfrcrange="-0.45 0.45" damping="1" axis="0 1 0"/>
                          <body name="r_forearm_dh_frame" pos="0 -0.1373 0">
                            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                          </body>
                          <body name="r_wrist_1" pos="0 -0.1373 0" quat="0.499998 0.5 0.500002 0.5">
                            <inertial pos="0 0 0" mass="0.1" diaginertia="1e-12 1e-12 1e-12"/>
                            <joint name="r_wrist_pitch" range="-1.13446 0.174533" actuatorfrcrange="-0.65 0.65" damping="1" axis="0 1 0"/>
                            <body name="r_hand" quat="1.32679e-06 0 0 1">
                              <inertial pos="0.07023 -0.00805 0.007" quat="0.0944172 0.693865 -0.0021349 0.713885" mass="0.213" diaginertia="0.00038046 0.000249474 0.000152066"/>
                              <joint name="r_wrist_yaw" range="-0.436332 0.436332" actuatorfrcrange="-0.65 0.65" damping="1"/>
                              <body name="r_gripper" pos="0.0625 0 0.016">
                                <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                              </body>
                              <body name="r_hand_dh_frame" pos="0.0625 0 0.016">
                                <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                      <body name="r_upper_arm_dh_frame" pos="0 0 0.08428" quat="9.38184e-07 9.38187e-07 0.707108 0.707105">
                        <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
              <body name="torso" pos="0.00231 0.1933 0">
                <inertial pos="0 0 0" mass="0.1" diaginertia="0 0 0"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
