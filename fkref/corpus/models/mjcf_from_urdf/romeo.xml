<!-- romeo: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 romeo_description/romeo.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="romeo">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_link">
      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
      <body name="body">
        <inertial pos="0.00932 0 -0.2119" quat="0.999942 0.000764068 -0.00641044 -0.00866031" mass="4.16277" diaginertia="0.241916 0.238167 0.0214372"/>
        <body name="LHipYawLink" pos="0 0.096 -0.20004">
          <inertial pos="-0.00871 -0.00022 0.06319" quat="0.707107 0 0 0.707107" mass="0.49477" diaginertia="0.00347998 0.00303668 0.000622773"/>
          <joint name="LHipYaw" range="-0.261799 0.261799" actuatorfrcrange="-9.2 9.2"/>
          <body name="LHipRollLink">
            <inertial pos="0.00293 -0.00027 0.00011" quat="0.5 0.5 -0.5 0.5" mass="0.6607" diaginertia="0.000935392 0.00089862 0.000509559"/>
            <joint name="LHipRoll" range="-0.261799 0.523599" actuatorfrcrange="-46.6 46.6" axis="1 0 0"/>
            <body name="LHipPitchLink">
              <inertial pos="-0.00971 0.00135 -0.15083" quat="0.707107 0 0 0.707107" mass="4.33935" diaginertia="0.133977 0.132895 0.0121687"/>
              <joint name="LHipPitch" range="-1.71042 0.401426" actuatorfrcrange="-46.6 46.6" axis="0 1 0"/>
              <body name="LKneePitchLink" pos="0 0 -0.32">
                <inertial pos="-0.00532 -0.00075 -0.12258" quat="0.707107 0 0 0.707107" mass="2.61063" diaginertia="0.0549663 0.054913 0.00398482"/>
                <joint name="LKneePitch" range="0 2.00713" actuatorfrcrange="-38.17 38.17" axis="0 1 0"/>
                <body name="LAnklePitchLink" pos="0 0 -0.29">
                  <inertial pos="0.00059 0.00051 0.00038" quat="0.5 0.5 -0.5 0.5" mass="0.5008" diaginertia="0.000527665 0.000429952 0.000281451"/>
                  <joint name="LAnklePitch" range="-0.523599 0.785398" actuatorfrcrange="-25.76 25.76" axis="0 1 0"/>
                  <body name="l_ankle">
                    <inertial pos="0.07856 -0.00603 -0.04513" quat="0.5 0.5 0.5 0.5" mass="1.07155" diaginertia="0.0162129 0.0147353 0.00350696"/>
                    <joint name="LAnkleRoll" range="-0.349066 0.349066" actuatorfrcrange="-25.76 25.76" axis="1 0 0"/>
                    <body name="l_sole" pos="0 0 -0.0684">
                      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                    </body>
                    <body name="LFsrRCenter_frame" pos="-0.04 0 -0.0646">
                      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                    </body>
                    <body name="LFsrCenter_frame" pos="0.073 0.02 -0.0646">
                      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                    </body>
                    <body name="LFsrFL_frame" pos="0.13 0.0337 -0.0646">
                      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                    </body>
                    <body name="LFsrFR_frame" pos="0.13 -0.0337 -0.0646">
                      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="RHipYawLink" pos="0 -0.096 -0.20004">
          <inertial pos="-0.00871 0.00022 0.06319" quat="0.707107 0 0 0.707107" mass="0.49477" diaginertia="0.00347998 0.00303668 0.000622773"/>
          <joint name="RHipYaw" range="-0.261799 0.261799" actuatorfrcrange="-9.2 9.2"/>
          <body name="RHipRollLink">
            <inertial pos="0.00293 0.00027 0.00011" quat="0.5 0.5 -0.5 0.5" mass="0.6607" diaginertia="0.000935392 0.00089862 0.000509559"/>
            <joint name="RHipRoll" range="-0.523599 0.261799" actuatorfrcrange="-46.6 46.6" axis="1 0 0"/>
            <body name="RHipPitchLink">
              <inertial pos="-0.00971 -0.00135 -0.15083" quat="0.707107 0 0 0.707107" mass="4.33935" diaginertia="0.133977 0.132895 0.0121687"/>
              <joint name="RHipPitch" range="-1.71042 0.401426" actuatorfrcrange="-46.6 46.6" axis="0 1 0"/>
              <body name="RKneePitchLink" pos="0 0 -0.32">
                <inertial pos="-0.00532 0.00075 -0.12258" quat="0.707107 0 0 0.707107" mass="2.61063" diaginertia="0.0549663 0.054913 0.00398482"/>
                <joint name="RKneePitch" range="0 2.00713" actuatorfrcrange="-38.17 38.17" axis="0 1 0"/>
                <body name="RAnklePitchLink" pos="0 0 -0.29">
                  <inertial pos="0.00059 -0.00051 0.00038" quat="0.5 0.5 -0.5 0.5" mass="0.5008" diaginertia="0.000527665 0.000429952 0.000281451"/>
                  <joint name="RAnklePitch" range="-0.523599 0.785398" actuatorfrcrange="-25.76 25.76" axis="0 1 0"/>
                  <body name="r_ankle">
                    <inertial pos="0.07856 0.00603 -0.04513" quat="0.5 0.5 0.5 0.5" mass="1.07155" diaginertia="0.0162129 0.0147353 0.00350696"/>
                    <joint name="RAnkleRoll" range="-0.349066 0.349066" actuatorfrcrange="-25.76 25.76" axis="1 0 0"/>
                    <body name="r_sole" pos="0 0 -0.0684">
                      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                    </body>
                    <body name="RFsrRCenter_frame" pos="-0.04 0 -0.0646">
                      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                    </body>
                    <body name="RFsrFR_frame" pos="0.13 -0.0337 -0.0646">
                      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                    </body>
                    <body name="RFsrCenter_frame" pos="0.073 0.02 -0.0646">
                      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                    </body>
                    <body name="RFsrFL_frame" pos="0.13 0.0337 -0.0646">
                      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="torso" pos="0 0 0.2">
          <inertial pos="0.0023 0 -0.04854" quat="0.989115 -0.0486887 -0.0775233 -0.115201" mass="9.9216" diaginertia="0.1299 0.126906 0.109983"/>
          <joint name="TrunkYaw" range="-0.785398 0.785398" actuatorfrcrange="-80.902 80.902"/>
          <body name="NeckYawLink" pos="0 0 0.0835">
            <inertial pos="0 0 -0.03074" quat="0.705948 -0.000617991 0.000612266 0.708263" mass="0.51016" diaginertia="0.00124608 0.00122159 0.000187962"/>
            <joint name="NeckYaw" range="-1.5708 1.5708" actuatorfrcrange="-3.662 3.662"/>
            <body name="NeckPitchLink">
              <inertial pos="-0.00472 0 0.04432" quat="0.998782 0.00864388 -0.0482678 -0.00546844" mass="0.23875" diaginertia="0.000871981 0.000818444 0.000232803"/>
              <joint name="NeckPitch" range="-0.349066 0.698132" actuatorfrcrange="-2.978 2.978" axis="0 1 0"/>
              <body name="HeadPitchLink" pos="0 0 0.09511">
                <inertial pos="0.00137 0 -0.00641" quat="0.535897 0.46071 0.461338 0.536403" mass="0.13981" diaginertia="7.25465e-05 5.4113e-05 3.86121e-05"/>
                <joint name="HeadPitch" range="-0.349066 0.279253" actuatorfrcrange="-2.57 2.57" axis="0 1 0"/>
                <body name="HeadRollLink">
                  <inertial pos="0.01617 0 0.00757" quat="0.700921 0.0251291 0.0384275 0.71176" mass="1.41282" diaginertia="0.0173232 0.0149698 0.00728935"/>
                  <joint name="HeadRoll" range="-0.349066 0.349066" actuatorfrcrange="-0.9 0.9" axis="1 0 0"/>
                  <body name="gaze" pos="0.11017 0 0.05426">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                  <body name="CameraLeftEye_frame" pos="0.11017 0.03192 0.05426">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                  <body name="CameraRight_frame" pos="0.11999 -0.04 0.09938">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                  <body name="ImuHeadGyrometer_frame" pos="-0.01135 -0.04225 0.16011" quat="0.707107 0 0 0.707107">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                  <body name="ImuHeadAccelerometer_frame" pos="-0.01135 -0.04225 0.16011" quat="0.707107 0 0 0.707107">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                  <body name="HeadTouchMiddle_frame" pos="0.001 0 0.1099" quat="0.707107 0 -0.707107 0">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                  <body name="CameraLeft_frame" pos="0.11999 0.04 0.09938">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                  <body name="CameraDepth_frame" pos="0.1403 -0.04708 0.14655" quat="0.380743 0.595848 0.595848 0.380743">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                  <body name="CameraRightEye_frame" pos="0.11017 -0.03192 0.05426">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                  <body name="HeadTouchFront_frame" pos="0.0312 0 0.1014" quat="0.82924 0 -0.558893 0">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                  <body name="HeadTouchRear_frame" pos="-0.0257 0 0.1045" quat="-0.618315 0 0.785931 0">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
          <body name="LShoulderPitchLink" pos="0.005 0.19 0" quat="0.973211 -0.0851385 -0.0186124 -0.212758">
            <inertial pos="0.00149 -0.03299 0.00018" quat="0.709164 0.704872 0.0115254 -0.0104183" mass="0.69402" diaginertia="0.00201011 0.00194066 0.000570572"/>
            <joint name="LShoulderPitch" range="-1.44478 2.22041" actuatorfrcrange="-19.095 19.095" axis="0 1 0"/>
            <body name="LShoulderYawLink" quat="0.976928 0 0 0.213571">
              <inertial pos="0.09367 0.01373 0.00103" quat="-0.0592115 0.702549 0.015696 0.708994" mass="0.57151" diaginertia="0.00664554 0.00656723 0.000676406"/>
              <joint name="LShoulderYaw" range="-0.430472 1.14032" actuatorfrcrange="-9.031 9.031"/>
              <body name="LElbowRollLink" pos="0.205 0 0" quat="0.996195 0.0871493 0 0">
                <inertial pos="-0.02231 -0.0024 0" quat="0.498282 0.499912 0.5001 0.501701" mass="0.39848" diaginertia="0.00080433 0.00077956 0.000178995"/>
                <joint name="LElbowRoll" range="-2.0944 2.0944" actuatorfrcrange="-7.404 7.404" axis="1 0 0"/>
                <body name="LElbowYawLink">
                  <inertial pos="0.06738 0.01043 -0.00031" quat="0.425887 0.505616 0.495153 0.563733" mass="0.31265" diaginertia="0.00212662 0.0021103 0.000346109"/>
                  <joint name="LElbowYaw" range="-1.5708 0" actuatorfrcrange="-6.02 6.02"/>
                  <body name="LWristRollLink" pos="0.1823 0 0">
                    <inertial pos="-0.0593 -5e-05 -0.00069" quat="0.504484 0.495077 0.496105 0.504257" mass="0.17563" diaginertia="0.000851197 0.000840586 6.69755e-05"/>
                    <joint name="LWristRoll" range="-3.66519 0.523599" actuatorfrcrange="-2.177 2.177" axis="1 0 0"/>
                    <body name="LWristYawLink">
                      <inertial pos="-0.00746 -0.00016 -0.00022" quat="0.498038 0.501119 0.500503 0.500335" mass="0.07595" diaginertia="3.91908e-05 3.81789e-05 1.45399e-05"/>
                      <joint name="LWristYaw" range="-0.436332 0.436332" actuatorfrcrange="-0.862 0.862"/>
                      <body name="l_wrist">
                        <inertial pos="0.06987 -0.00381 -0.00165" quat="-0.0505577 0.707877 -0.0861718 0.699235" mass="0.16569" diaginertia="0.00115684 0.00107926 0.000109923"/>
                        <joint name="LWristPitch" range="-0.977384 0.977384" actuatorfrcrange="-0.6 0.6" axis="0 1 0"/>
                        <body name="l_gripper" pos="0.09 0 -0.02" quat="0.707107 -0.707107 0 0">
                          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                        </body>
                        <body name="LFinger11Link" pos="0.10937 0.02468 0.00329" quat="0.860022 -0.0309844 0.506591 0.0526012">
                          <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                          <joint name="LHand" range="0 1" axis="0.121869 -0.992546 -4.37114e-08"/>
                          <body name="LFinger12Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                            <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                            <joint name="LFinger12" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                            <body name="LFinger13Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                              <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                              <joint name="LFinger13" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                            </body>
                          </body>
                        </body>
                        <body name="LFinger21Link" pos="0.11525 0 0.00329" quat="0.861629 0 0.507538 2.21852e-08">
                          <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                          <joint name="LFinger21" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                          <body name="LFinger22Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                            <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                            <joint name="LFinger22" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                            <body name="LFinger23Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                              <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                              <joint name="LFinger23" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                            </body>
                          </body>
                        </body>
                        <body name="LFinger31Link" pos="0.09936 -0.02478 0.00329" quat="0.860022 0.0309845 0.506591 -0.0526012">
                          <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                          <joint name="LFinger31" range="0 1.06465" axis="-0.121869 -0.992546 -4.37114e-08"/>
                          <body name="LFinger32Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                            <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                            <joint name="LFinger32" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                            <body name="LFinger33Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                              <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                              <joint name="LFinger33" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                            </body>
                          </body>
                        </body>
                        <body name="LThumb1Link" pos="0.07115 -0.02465 -0.01233" quat="0.232031 0.606639 0.191272 -0.735912">
                          <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                          <joint name="LThumb1" range="-1.06465 0" axis="-0.573576 0.819152 1.05097e-07"/>
                          <body name="LThumb2Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                            <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                            <joint name="LThumb2" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                            <body name="LThumb3Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                              <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                              <joint name="LThumb3" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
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
          <body name="RShoulderPitchLink" pos="0.005 -0.19 0" quat="0.973211 0.0851385 -0.0186124 0.212758">
            <inertial pos="0.00149 0.03299 0.00018" quat="0.709164 0.704872 -0.0115254 0.0104183" mass="0.69402" diaginertia="0.00201011 0.00194066 0.000570572"/>
            <joint name="RShoulderPitch" range="-1.44478 2.22041" actuatorfrcrange="-19.095 19.095" axis="0 1 0"/>
            <body name="RShoulderYawLink" quat="0.976928 0 0 -0.213571">
              <inertial pos="0.09367 -0.01373 0.00103" quat="0.730007 -0.140684 -0.126512 0.656729" mass="0.57151" diaginertia="0.00482392 0.00242075 0.00240317"/>
              <joint name="RShoulderYaw" range="-1.14032 0.430472" actuatorfrcrange="-9.031 9.031"/>
              <body name="RElbowRollLink" pos="0.205 0 0" quat="0.996195 -0.0871493 0 0">
                <inertial pos="-0.02231 0.0024 0" quat="0.498282 0.499912 0.5001 0.501701" mass="0.39848" diaginertia="0.00080433 0.00077956 0.000178995"/>
                <joint name="RElbowRoll" range="-2.0944 2.0944" actuatorfrcrange="-7.404 7.404" axis="1 0 0"/>
                <body name="RElbowYawLink">
                  <inertial pos="0.06738 -0.01043 -0.00031" quat="0.743189 0.00160193 0.00135059 0.669079" mass="0.31265" diaginertia="0.00160661 0.000871158 0.000735454"/>
                  <joint name="RElbowYaw" range="0 1.5708" actuatorfrcrange="-6.02 6.02"/>
                  <body name="RWristRollLink" pos="0.1823 0 0">
                    <inertial pos="-0.0593 5e-05 -0.00069" quat="0.504484 0.495077 0.496105 0.504257" mass="0.17563" diaginertia="0.000851197 0.000840586 6.69755e-05"/>
                    <joint name="RWristRoll" range="-0.523599 3.66519" actuatorfrcrange="-2.177 2.177" axis="1 0 0"/>
                    <body name="RWristYawLink">
                      <inertial pos="-0.00746 0.00016 -0.00022" quat="0.498038 0.501119 0.500503 0.500335" mass="0.07595" diaginertia="3.91908e-05 3.81789e-05 1.45399e-05"/>
                      <joint name="RWristYaw" range="-0.436332 0.436332" actuatorfrcrange="-0.862 0.862"/>
                      <body name="r_wrist">
                        <inertial pos="0.06987 0.00381 -0.00165" quat="0 0.707107 0 0.707107" mass="0.16569" diaginertia="0.00115367 0.00107982 0.000112529"/>
                        <joint name="RWristPitch" range="-0.977384 0.977384" actuatorfrcrange="-0.6 0.6" axis="0 1 0"/>
                        <body name="r_gripper" pos="0.09 0 -0.02" quat="0.707107 -0.707107 0 0">
                          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                        </body>
                        <body name="RFinger11Link" pos="0.10937 -0.02468 0.00329" quat="0.860022 0.0309845 0.506591 -0.0526012">
                          <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                          <joint name="RHand" range="0 1" axis="-0.121869 -0.992546 -4.37114e-08"/>
                          <body name="RFinger12Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                            <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                            <joint name="RFinger12" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                            <body name="RFinger13Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                              <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                              <joint name="RFinger13" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                            </body>
                          </body>
                        </body>
                        <body name="RFinger21Link" pos="0.11525 0 0.00329" quat="0.861629 0 0.507538 2.21852e-08">
                          <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                          <joint name="RFinger21" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                          <body name="RFinger22Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                            <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                            <joint name="RFinger22" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                            <body name="RFinger23Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                              <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                              <joint name="RFinger23" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                            </body>
                          </body>
                        </body>
                        <body name="RFinger31Link" pos="0.09936 0.02478 0.00329" quat="0.860022 -0.0309844 0.506591 0.0526012">
                          <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                          <joint name="RFinger31" range="0 1.06465" axis="0.121869 -0.992546 -4.37114e-08"/>
                          <body name="RFinger32Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                            <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                            <joint name="RFinger32" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                            <body name="RFinger33Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                              <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                              <joint name="RFinger33" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                            </body>
                          </body>
                        </body>
                        <body name="RThumb1Link" pos="0.07115 0.02465 -0.01233" quat="0.232031 -0.606639 0.191272 0.735912">
                          <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                          <joint name="RThumb1" range="-1.06465 0" axis="0.573576 0.819152 1.05097e-07"/>
                          <body name="RThumb2Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                            <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                            <joint name="RThumb2" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
                            <body name="RThumb3Link" pos="0.01818 0 0" quat="0.861629 0 0.507538 2.21852e-08">
                              <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                              <joint name="RThumb3" range="0 1.06465" axis="0 -1 -4.37114e-08"/>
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
        <body name="ImuTorsoGyrometer_frame" pos="0.06185 0.0087 -0.1582">
          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
        </body>
        <body name="ImuTorsoAccelerometer_frame" pos="0.06185 0.0087 -0.1582">
          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>

  <equality>
    <joint joint1="LFinger12" joint2="LHand"/>
    <joint joint1="LFinger13" joint2="LHand"/>
    <joint joint1="LFinger21" joint2="LHand"/>
    <joint joint1="LFinger22" joint2="LHand"/>
    <joint joint1="LFinger23" joint2="LHand"/>
    <joint joint1="LFinger31" joint2="LHand"/>
    <joint joint1="LFinger32" joint2="LHand"/>
    <joint joint1="LFinger33" joint2="LHand"/>
    <joint joint1="LThumb1" joint2="LHand" polycoef="0 -1 0 0 0"/>
    <joint joint1="LThumb2" joint2="LHand"/>
    <joint joint1="LThumb3" joint2="LHand"/>
    <joint joint1="RFinger12" joint2="RHand"/>
    <joint joint1="RFinger13" joint2="RHand"/>
    <joint joint1="RFinger21" joint2="RHand"/>
    <joint joint1="RFinger22" joint2="RHand"/>
    <joint joint1="RFinger23" joint2="RHand"/>
    <joint joint1="RFinger31" joint2="RHand"/>
    <joint joint1="RFinger32" joint2="RHand"/>
    <joint joint1="RFinger33" joint2="RHand"/>
    <joint joint1="RThumb1" joint2="RHand" polycoef="0 -1 0 0 0"/>
    <joint joint1="RThumb2" joint2="RHand"/>
    <joint joint1="RThumb3" joint2="RHand"/>
  </equality>
</mujoco>
