<!-- anymal-anymal_c_simple: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 anymal_c_simple_description/anymal.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="anymal">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base">
      <body name="base_inertia">
        <inertial pos="-0.018 -0.002 0.024" quat="0.0229565 0.708436 0.0152697 0.705236" mass="6.222" diaginertia="0.372509 0.370926 0.0178898"/>
      </body>
      <body name="top_shell">
        <inertial pos="-0.00777 -0.00013 0.06523" quat="0.000271563 0.714734 -0.000185815 0.699396" mass="0.534" diaginertia="0.0315348 0.0258739 0.00663617"/>
      </body>
      <body name="bottom_shell">
        <inertial pos="-0.00333 1e-05 -0.07705" quat="4.84989e-05 0.707646 -2.49752e-05 0.706567" mass="1.15" diaginertia="0.0685355 0.0613439 0.0092734"/>
      </body>
      <body name="remote">
        <inertial pos="-0.171 0.002 0.096" quat="0.0322543 0.712279 -0.017762 0.70093" mass="0.3262" diaginertia="0.00124046 0.00116823 0.000525087"/>
      </body>
      <body name="handle">
        <inertial pos="0.37801 0 0.1372" quat="0.704637 0.704636 -0.0590562 0.0590562" mass="0.314" diaginertia="0.00153633 0.00115419 0.00071584"/>
      </body>
      <body name="face_front" pos="0.4145 0 0">
        <inertial pos="0.042 -0.001 0.004" quat="0.71046 0.702631 -0.0253412 0.0302262" mass="0.73" diaginertia="0.00524442 0.00432046 0.00264276"/>
        <body name="depth_camera_front_camera" pos="0.04715 0 -0.0292" quat="0.965926 0 0.258819 0">
          <inertial pos="-0.021 -0.002 0.025" quat="0.320636 0.847069 0.302187 0.297238" mass="0.16043" diaginertia="0.000683674 0.000683674 0.000683674"/>
          <body name="depth_camera_front_camera_parent" pos="0.0255 0.0175 0">
            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
            <body name="depth_camera_front_depth_optical_frame" quat="0.5 -0.5 0.5 -0.5">
              <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
            </body>
            <body name="depth_camera_front_color_frame" pos="0 0.015 0">
              <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
              <body name="depth_camera_front_color_optical_frame" quat="0.5 -0.5 0.5 -0.5">
                <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
              </body>
            </body>
          </body>
        </body>
        <body name="wide_angle_camera_front_camera" pos="0.0985 0 0.01497">
          <inertial pos="-0.053 -0.001 0.025" quat="0.876205 -0.130162 -0.340735 0.314995" mass="0.287" diaginertia="0.000961606 0.000936243 0.000100938"/>
          <body name="wide_angle_camera_front_camera_parent" quat="0.5 -0.5 0.5 -0.5">
            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
          </body>
        </body>
      </body>
      <body name="face_rear" pos="-0.4145 0 0" quat="0 0 0 1">
        <inertial pos="0.042 -0.001 0.004" quat="0.71046 0.702631 -0.0253412 0.0302262" mass="0.73" diaginertia="0.00524442 0.00432046 0.00264276"/>
        <body name="depth_camera_rear_camera" pos="0.04715 0 -0.0292" quat="0.965926 0 0.258819 0">
          <inertial pos="-0.021 -0.002 0.025" quat="0.320636 0.847069 0.302187 0.297238" mass="0.16043" diaginertia="0.000683674 0.000683674 0.000683674"/>
          <body name="depth_camera_rear_camera_parent" pos="0.0255 0.0175 0">
            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
            <body name="depth_camera_rear_depth_optical_frame" quat="0.5 -0.5 0.5 -0.5">
              <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
            </body>
            <body name="depth_camera_rear_color_frame" pos="0 0.015 0">
              <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
              <body name="depth_camera_rear_color_optical_frame" quat="0.5 -0.5 0.5 -0.5">
                <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
              </body>
            </body>
          </body>
        </body>
        <body name="wide_angle_camera_rear_camera" pos="0.0985 0 0.01497">
          <inertial pos="-0.053 -0.001 0.025" quat="0.876205 -0.130162 -0.340735 0.314995" mass="0.287" diaginertia="0.000961606 0.000936243 0.000100938"/>
          <body name="wide_angle_camera_rear_camera_parent" quat="0.5 -0.5 0.5 -0.5">
            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
          </body>
        </body>
      </body>
      <body name="battery">
        <inertial pos="-0.00067 -0.00023 -0.03362" quat="0.00113295 0.707517 -0.000689295 0.706695" mass="5.53425" diaginertia="0.0748273 0.0722343 0.00749423"/>
      </body>
      <body name="docking_hatch_cover" pos="0.343 0 -0.07">
        <inertial pos="-0.003 0 0.005" quat="0 0.707219 0 0.706994" mass="0.065" diaginertia="0.00171883 0.00110971 0.00063283"/>
      </body>
      <body name="imu_link" pos="0.2488 0.00835 0.04628" quat="0.707107 0 0 0.707107">
        <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.01" diaginertia="9.6e-07 5.63333e-07 5.63333e-07"/>
      </body>
      <body name="depth_camera_left_camera" pos="0 0.07646 0.02905" quat="0.683013 -0.183013 0.183013 0.683013">
        <inertial pos="-0.021 -0.002 0.025" quat="0.320636 0.847069 0.302187 0.297238" mass="0.16043" diaginertia="0.000683674 0.000683674 0.000683674"/>
        <body name="depth_camera_left_camera_parent" pos="0.0255 0.0175 0">
          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
          <body name="depth_camera_left_depth_optical_frame" quat="0.5 -0.5 0.5 -0.5">
            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
          </body>
          <body name="depth_camera_left_color_frame" pos="0 0.015 0">
            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
            <body name="depth_camera_left_color_optical_frame" quat="0.5 -0.5 0.5 -0.5">
              <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
            </body>
          </body>
        </body>
      </body>
      <body name="depth_camera_right_camera" pos="0 -0.07646 0.02905" quat="0.683013 0.183013 0.183013 -0.683013">
        <inertial pos="-0.021 -0.002 0.025" quat="0.320636 0.847069 0.302187 0.297238" mass="0.16043" diaginertia="0.000683674 0.000683674 0.000683674"/>
        <body name="depth_camera_right_camera_parent" pos="0.0255 0.0175 0">
          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
          <body name="depth_camera_right_depth_optical_frame" quat="0.5 -0.5 0.5 -0.5">
            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
          </body>
          <body name="depth_camera_right_color_frame" pos="0 0.015 0">
            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
            <body name="depth_camera_right_color_optical_frame" quat="0.5 -0.5 0.5 -0.5">
              <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
            </body>
          </body>
        </body>
      </body>
      <body name="lidar_cage" pos="-0.364 0 0.0735">
        <inertial pos="0.002 0 0.099" quat="0.999995 0 -0.00300346 0" mass="0.545" diaginertia="0.00315632 0.00235722 0.00132639"/>
        <body name="lidar" pos="0 0 0.0687" quat="0.707107 0 0 -0.707107">
          <inertial pos="-0.012 0.001 -0.008" quat="0.160129 0.811912 0.184436 0.530227" mass="0.695" diaginertia="0.00152317 0.00132683 0.000728024"/>
        </body>
      </body>
      <body name="LF_HAA" pos="0.2999 0.104 0" quat="0.258819 0.965926 0 0">
        <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.04" diaginertia="0.00189666 0.00168695 0.00104073"/>
        <body name="LF_HIP">
          <inertial pos="0 0 0" mass="0.001" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="LF_HAA" range="-0.72 0.49" actuatorfrcrange="-80 80" axis="1 0 0"/>
          <body name="LF_hip_fixed" quat="0.258819 -0.965926 0 0">
            <inertial pos="0.048 0.008 -0.003" quat="0.183025 0.69162 0.160714 0.679953" mass="0.74" diaginertia="0.00393625 0.00376294 0.00139"/>
            <body name="LF_HFE" pos="0.0599 0.08381 0" quat="0.707107 0 0 0.707107">
              <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.04" diaginertia="0.00189666 0.00168695 0.00104073"/>
              <body name="LF_THIGH">
                <inertial pos="0 0 0" mass="0.001" diaginertia="1e-06 1e-06 1e-06"/>
                <joint name="LF_HFE" range="-9.42478 9.42478" actuatorfrcrange="-80 80" axis="1 0 0"/>
                <body name="LF_thigh_fixed" quat="0.707107 0 0 -0.707107">
                  <inertial pos="0 0.018 -0.169" quat="0.7057 0.052257 -0.0526164 0.704619" mass="1.03" diaginertia="0.0196895 0.0186445 0.00246148"/>
                  <body name="LF_KFE" pos="0 0.1003 -0.285" quat="0.707107 0 0 0.707107">
                    <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.04" diaginertia="0.00189666 0.00168695 0.00104073"/>
                    <body name="LF_SHANK">
                      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-06 1e-06 1e-06"/>
                      <joint name="LF_KFE" range="-9.42478 9.42478" actuatorfrcrange="-80 80" axis="1 0 0"/>
                      <body name="LF_shank_fixed" quat="0.707107 0 0 -0.707107">
                        <inertial pos="0.03463 0.00688 0.00098" quat="0.500278 0.513244 0.498374 0.487777" mass="0.33742" diaginertia="0.00111033 0.0008942 0.000326578"/>
                        <body name="LF_FOOT" pos="0.08795 0.01305 -0.33797">
                          <inertial pos="0.00948 -0.00948 0.1468" quat="0.923768 0.00595834 -0.0143846 0.382636" mass="0.25" diaginertia="0.00317737 0.00316911 8.01894e-05"/>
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
      <body name="RF_HAA" pos="0.2999 -0.104 0" quat="0.258819 -0.965926 0 0">
        <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.04" diaginertia="0.00189666 0.00168695 0.00104073"/>
        <body name="RF_HIP">
          <inertial pos="0 0 0" mass="0.001" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="RF_HAA" range="-0.49 0.72" actuatorfrcrange="-80 80" axis="1 0 0"/>
          <body name="RF_hip_fixed" quat="0.258819 0.965926 0 0">
            <inertial pos="0.048 -0.008 -0.003" quat="-0.183025 0.69162 -0.160714 0.679953" mass="0.74" diaginertia="0.00393625 0.00376294 0.00139"/>
            <body name="RF_HFE" pos="0.0599 -0.08381 0" quat="0.707107 0 0 -0.707107">
              <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.04" diaginertia="0.00189666 0.00168695 0.00104073"/>
              <body name="RF_THIGH">
                <inertial pos="0 0 0" mass="0.001" diaginertia="1e-06 1e-06 1e-06"/>
                <joint name="RF_HFE" range="-9.42478 9.42478" actuatorfrcrange="-80 80" axis="-1 0 0"/>
                <body name="RF_thigh_fixed" quat="0.707107 0 0 0.707107">
                  <inertial pos="0 -0.018 -0.169" quat="0.704619 -0.0526164 0.052257 0.7057" mass="1.03" diaginertia="0.0196895 0.0186445 0.00246148"/>
                  <body name="RF_KFE" pos="0 -0.1003 -0.285" quat="0.707107 0 0 -0.707107">
                    <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.04" diaginertia="0.00189666 0.00168695 0.00104073"/>
                    <body name="RF_SHANK">
                      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-06 1e-06 1e-06"/>
                      <joint name="RF_KFE" range="-9.42478 9.42478" actuatorfrcrange="-80 80" axis="-1 0 0"/>
                      <body name="RF_shank_fixed" quat="0.707107 0 0 0.707107">
                        <inertial pos="0.03463 -0.00688 0.00098" quat="0.487777 0.498374 0.513244 0.500278" mass="0.33742" diaginertia="0.00111033 0.0008942 0.000326578"/>
                        <body name="RF_FOOT" pos="0.08795 -0.01305 -0.33797">
                          <inertial pos="0.00948 0.00948 0.1468" quat="0.382636 -0.0143846 0.00595834 0.923768" mass="0.25" diaginertia="0.00317737 0.00316911 8.01894e-05"/>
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
      <body name="LH_HAA" pos="-0.2999 0.104 0" quat="0 0 0.965926 -0.258819">
        <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.04" diaginertia="0.00189666 0.00168695 0.00104073"/>
        <body name="LH_HIP">
          <inertial pos="0 0 0" mass="0.001" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="LH_HAA" range="-0.72 0.49" actuatorfrcrange="-80 80" axis="-1 0 0"/>
          <body name="LH_hip_fixed" quat="0 0 0.965926 -0.258819">
            <inertial pos="-0.048 0.008 -0.003" quat="0.160714 0.679953 0.183025 0.69162" mass="0.74" diaginertia="0.00393625 0.00376294 0.00139"/>
            <body name="LH_HFE" pos="-0.0599 0.08381 0" quat="0.707107 0 0 0.707107">
              <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.04" diaginertia="0.00189666 0.00168695 0.00104073"/>
              <body name="LH_THIGH">
                <inertial pos="0 0 0" mass="0.001" diaginertia="1e-06 1e-06 1e-06"/>
                <joint name="LH_HFE" range="-9.42478 9.42478" actuatorfrcrange="-80 80" axis="1 0 0"/>
                <body name="LH_thigh_fixed" quat="0.707107 0 0 -0.707107">
                  <inertial pos="0 0.018 -0.169" quat="0.704619 0.0526164 -0.052257 0.7057" mass="1.03" diaginertia="0.0196895 0.0186445 0.00246148"/>
                  <body name="LH_KFE" pos="0 0.1003 -0.285" quat="0.707107 0 0 0.707107">
                    <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.04" diaginertia="0.00189666 0.00168695 0.00104073"/>
                    <body name="LH_SHANK">
                      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-06 1e-06 1e-06"/>
                      <joint name="LH_KFE" range="-9.42478 9.42478" actuatorfrcrange="-80 80" axis="1 0 0"/>
                      <body name="LH_shank_fixed" quat="0.707107 0 0 -0.707107">
                        <inertial pos="-0.03463 0.00688 0.00098" quat="0.498374 0.487777 0.500278 0.513244" mass="0.33742" diaginertia="0.00111033 0.0008942 0.000326578"/>
                        <body name="LH_FOOT" pos="-0.08795 0.01305 -0.33797">
                          <inertial pos="-0.00948 -0.00948 0.1468" quat="0.382636 0.0143846 -0.00595834 0.923768" mass="0.25" diaginertia="0.00317737 0.00316911 8.01894e-05"/>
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
      <body name="RH_HAA" pos="-0.2999 -0.104 0" quat="0 0 -0.965926 -0.258819">
        <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.04" diaginertia="0.00189666 0.00168695 0.00104073"/>
        <body name="RH_HIP">
          <inertial pos="0 0 0" mass="0.001" diaginertia="1e-06 1e-06 1e-06"/>
          <joint name="RH_HAA" range="-0.49 0.72" actuatorfrcrange="-80 80" axis="-1 0 0"/>
          <body name="RH_hip_fixed" quat="0 0 -0.965926 -0.258819">
            <inertial pos="-0.048 -0.008 -0.003" quat="-0.160714 0.679953 -0.183025 0.69162" mass="0.74" diaginertia="0.00393625 0.00376294 0.00139"/>
            <body name="RH_HFE" pos="-0.0599 -0.08381 0" quat="0.707107 0 0 -0.707107">
              <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.04" diaginertia="0.00189666 0.00168695 0.00104073"/>
              <body name="RH_THIGH">
                <inertial pos="0 0 0" mass="0.001" diaginertia="1e-06 1e-06 1e-06"/>
                <joint name="RH_HFE" range="-9.42478 9.42478" actuatorfrcrange="-80 80" axis="-1 0 0"/>
                <body name="RH_thigh_fixed" quat="0.707107 0 0 0.707107">
                  <inertial pos="0 -0.018 -0.169" quat="0.7057 -0.052257 0.0526164 0.704619" mass="1.03" diaginertia="0.0196895 0.0186445 0.00246148"/>
                  <body name="RH_KFE" pos="0 -0.1003 -0.285" quat="0.707107 0 0 -0.707107">
                    <inertial pos="-0.063 7e-05 0.00046" quat="0.291468 0.684993 0.297299 0.597867" mass="2.04" diaginertia="0.00189666 0.00168695 0.00104073"/>
                    <body name="RH_SHANK">
                      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-06 1e-06 1e-06"/>
                      <joint name="RH_KFE" range="-9.42478 9.42478" actuatorfrcrange="-80 80" axis="-1 0 0"/>
                      <body name="RH_shank_fixed" quat="0.707107 0 0 0.707107">
                        <inertial pos="-0.03463 -0.00688 0.00098" quat="0.513244 0.500278 0.487777 0.498374" mass="0.33742" diaginertia="0.00111033 0.0008942 0.000326578"/>
                        <body name="RH_FOOT" pos="-0.08795 -0.01305 -0.33797">
                          <inertial pos="-0.00948 0.00948 0.1468" quat="0.923768 -0.00595834 0.0143846 0.382636" mass="0.25" diaginertia="0.00317737 0.00316911 8.01894e-05"/>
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
      <body name="hatch">
        <inertial pos="0.116 0 0.0758" quat="0.880476 -0.115917 -0.364705 0.279848" mass="0.142" diaginertia="0.001 0.001 0.001"/>
      </body>
    </body>
  </worldbody>
</mujoco>
