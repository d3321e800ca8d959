<!-- romeo_laas_small: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 romeo_description/romeo_laas_small.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="RomeoH37">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_link">
      <body name="body">
        <inertial pos="0.02825 0 -0.16653" quat="0.949742 0.000365414 0.313033 0.000762382" mass="5.11337" diaginertia="0.0503521 0.0503521 0.0503521"/>
        <body name="AccelerometerDownTorso_sensor" pos="0.06185 0.0087 -0.1582"/>
        <body name="GyrometerDownTorso_sensor" pos="0.06185 0.0087 -0.1582"/>
        <body name="torso">
          <inertial pos="0.01512 0 0.06743" quat="0.633722 0.637347 -0.310176 0.309801" mass="5.85463" diaginertia="0.0716946 0.0507881 0.0326806"/>
          <joint name="TrunkYaw" range="-0.7575 0.7575" actuatorfrcrange="-28.021 28.021"/>
          <body name="NeckYaw_link" pos="0.0548 0 0.1675" quat="1 0 -1.49012e-08 0">
            <inertial pos="-0.00635646 0 -0.030002" quat="0.999259 -0.00257069 0.0379272 -0.00606316" mass="0.377845" diaginertia="0.000280396 0.000260189 8.30092e-05"/>
            <joint name="NeckYaw_joint" range="-2.0595 2.0595" actuatorfrcrange="-7.324 7.324" axis="0.173651 0 0.984807"/>
            <body name="NeckPitch_link" quat="1 0 -1.49012e-08 0">
              <inertial pos="0.00372 0 0.04811" quat="0.953941 0.0831849 -0.245172 0.151548" mass="0.345282" diaginertia="0.000552005 0.00044891 0.000223096"/>
              <joint name="NeckPitch_joint" range="-0.3142 0.6632" actuatorfrcrange="-5.956 5.956" axis="0 1 0"/>
              <body name="HeadPitch_link" pos="0 0 0.0951">
                <inertial pos="0.0014 0 -0.00462" quat="0.579385 0.410765 0.417588 0.56675" mass="0.158407" diaginertia="7.43879e-05 7.17991e-05 2.0703e-05"/>
                <joint name="HeadPitch_joint" range="-0.2571 0.2971" actuatorfrcrange="-2.57 2.57" axis="0 1 0"/>
                <body name="HeadRoll_link">
                  <inertial pos="0.01263 0 0.07498" quat="0.921354 -0.0108583 -0.376419 0.0964256" mass="2.07047" diaginertia="0.0120595 0.0110661 0.00648253"/>
                  <joint name="HeadRoll_joint" range="-0.4887 0.4887" actuatorfrcrange="-3.748 3.748" axis="1 0 0"/>
                  <body name="AccelerometerHead_sensor" pos="-0.01135 -0.04225 0.16011" quat="0.707105 0 0 0.707108"/>
                  <body name="CameraLeft_sensor" pos="0.11229 0.04 0.09938"/>
                  <body name="CameraRight_sensor" pos="0.11229 -0.04 0.09938"/>
                  <body name="GyrometerHead_sensor" pos="-0.01135 -0.04225 0.16011" quat="0.707105 0 0 0.707108"/>
                  <body name="HeadRollCollision_shape" pos="0.026 0 0.065"/>
                  <body name="Head_effector"/>
                  <body name="gaze" pos="0.11017 0 0.05426"/>
                </body>
              </body>
            </body>
          </body>
          <body name="LShoulderPitch_link" pos="0.049862 0.19 0.073851" quat="1 7.4506e-09 3.72529e-09 0">
            <inertial pos="-0.0112798 -0.0260712 0.00468882" quat="0.719598 0.653709 -0.143381 -0.185165" mass="0.541429" diaginertia="0.000384508 0.000363378 0.000135396"/>
            <joint name="LShoulderPitch_joint" range="-1.3491 2.2462" actuatorfrcrange="-19.095 19.095" axis="0.417025 0.895055 -0.15801"/>
            <body name="LShoulderYaw_link" quat="1 1.49012e-08 5.58795e-09 -2.79397e-08">
              <inertial pos="0.0965281 0.00465308 0.00168775" quat="0.235515 0.821029 0.185964 0.485655" mass="0.861545" diaginertia="0.00240225 0.00240225 0.00240225"/>
              <joint name="LShoulderYaw_joint" range="-0.5768 0.9242" actuatorfrcrange="-9.031 9.031" axis="0.0401398 0.155542 0.987013"/>
              <body name="LShoulderYawCollision_shape" pos="0.0925 0 -0.005" quat="0.499998 0.5 0.500002 0.5"/>
              <body name="LElbowRoll_link" pos="0.210824 7.40511e-09 -0.008631" quat="1 -1.28057e-09 0 -4.65661e-09">
                <inertial pos="-0.0348859 -0.0011589 -0.00148134" quat="0.52448 0.494424 0.467309 0.511946" mass="0.600439" diaginertia="0.000508179 0.000457688 0.000205722"/>
                <joint name="LElbowRoll_joint" range="-2.2148 1.9042" actuatorfrcrange="-7.404 7.404" axis="0.998889 0.0139984 0.044995"/>
                <body name="LElbowYaw_link" quat="1 -7.4752e-09 -9.3132e-09 1.06288e-09">
                  <inertial pos="0.068523 0.0097 0.00458766" quat="0.579532 0.632041 0.325142 0.398684" mass="0.460203" diaginertia="0.00100316 0.00100316 0.00100316"/>
                  <joint name="LElbowYaw_joint" range="-1.5228 0.0044" actuatorfrcrange="-6.02 6.02" axis="-0.0449994 0 0.998987"/>
                  <body name="LElbowYawCollision_shape" pos="0.0825 0 0.005" quat="0.499998 0.5 0.500002 0.5"/>
                  <body name="LWristRoll_link" pos="0.190404 -4.65661e-10 0.008631" quat="1 8.117e-12 -3.72529e-09 4.66499e-10">
                    <inertial pos="-0.0592449 6e-05 -0.00144745" quat="0.533383 0.459296 0.454456 0.545911" mass="0.218316" diaginertia="0.000384351 0.000373722 9.31588e-05"/>
                    <joint name="LWristRoll_joint" range="-3.6303 0.4887" actuatorfrcrange="-2.177 2.177" axis="0.998987 0 0.0449994"/>
                    <body name="LWristYaw_link">
                      <inertial pos="-0.00657144 0.00017 -0.000115829" quat="0.497115 0.500416 0.476392 0.524892" mass="0.0758774" diaginertia="3.525e-05 3.48294e-05 1.5529e-05"/>
                      <joint name="LWristYaw_joint" range="-0.37 0.37" actuatorfrcrange="-0.862 0.862" axis="-0.0449994 0 0.998987"/>
                      <body name="l_wrist">
                        <inertial pos="0.07358 -0.00628 -0.00098" quat="0.150364 0.524335 0.507863 0.666737" mass="0.442191" diaginertia="0.00111086 0.000986623 0.000156611"/>
                        <joint name="LWristPitch_joint" range="-0.988 0.8969" actuatorfrcrange="-0.6 0.6" axis="0 1 0"/>
                        <body name="LArm_effector"/>
                        <body name="l_gripper" pos="-0.0579412 -0.0159 -0.00260997" quat="-0.0159128 0.0159146 -0.706929 -0.706926">
                          <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                          <joint name="l_gripper_joint" range="0 1" actuatorfrcrange="-0.649997 0.649997" axis="1 0 0"/>
                        </body>
                        <body name="LWristPitchPillCollision_shape" pos="0.09 0 0" quat="0.499998 0.5 0.500002 0.5"/>
                        <body name="LWristPitchSphereCollision_shape" pos="0.095 -0.01 -0.005"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
          <body name="RShoulderPitch_link" pos="0.049862 -0.19 0.073851" quat="1 -7.4506e-09 3.72529e-09 0">
            <inertial pos="-0.0112798 0.0260712 0.00468882" quat="0.620921 0.740376 0.217689 0.137522" mass="0.541429" diaginertia="0.000385487 0.000362868 0.000134928"/>
            <joint name="RShoulderPitch_joint" range="-1.4554 2.1399" actuatorfrcrange="-19.095 19.095" axis="-0.417025 0.895055 0.15801"/>
            <body name="RShoulderYaw_link" quat="1 -1.49011e-08 7.4506e-09 -3.21306e-08">
              <inertial pos="0.0965281 -0.00465308 0.00168775" quat="-0.151243 0.839638 -0.122867 0.506989" mass="0.861545" diaginertia="0.00353668 0.003106 0.000564048"/>
              <joint name="RShoulderYaw_joint" range="-1.0985 0.4025" actuatorfrcrange="-9.031 9.031" axis="0.0401398 -0.155542 0.987013"/>
              <body name="RElbowRoll_link" pos="0.210824 -1.48548e-08 -0.008631" quat="1 3.34694e-09 3.72529e-09 -3.95812e-08">
                <inertial pos="-0.0348859 0.0011589 -0.00148134" quat="0.504138 0.481951 0.480335 0.531832" mass="0.600439" diaginertia="0.00050779 0.00045765 0.000206151"/>
                <joint name="RElbowRoll_joint" range="-1.9047 2.2143" actuatorfrcrange="-7.404 7.404" axis="0.998889 -0.0139984 0.044995"/>
                <body name="RElbowYaw_link" quat="1 7.4752e-09 -9.3132e-09 -1.06288e-09">
                  <inertial pos="0.068523 -0.0097 0.00458766" quat="0.506443 0.474025 0.545145 0.470779" mass="0.460203" diaginertia="0.0012792 0.00122896 0.000501311"/>
                  <joint name="RElbowYaw_joint" range="-0.0047 1.5225" actuatorfrcrange="-6.02 6.02" axis="-0.0449994 0 0.998987"/>
                  <body name="RWristRoll_link" pos="0.190404 4.65661e-10 0.008631" quat="1 -8.117e-12 -3.72529e-09 -4.66499e-10">
                    <inertial pos="-0.0592449 -6e-05 -0.00144745" quat="0.540183 0.45602 0.457739 0.539187" mass="0.218316" diaginertia="0.000384336 0.000373726 9.31699e-05"/>
                    <joint name="RWristRoll_joint" range="-0.4887 3.6303" actuatorfrcrange="-2.177 2.177" axis="0.998987 0 0.0449994"/>
                    <body name="RWristYaw_link">
                      <inertial pos="-0.00657144 -0.00017 -0.000115829" quat="0.502181 0.499894 0.476935 0.520051" mass="0.0758774" diaginertia="3.52501e-05 3.48299e-05 1.55284e-05"/>
                      <joint name="RWristYaw_joint" range="-0.37 0.37" actuatorfrcrange="-0.862 0.862" axis="-0.0449994 0 0.998987"/>
                      <body name="r_wrist">
                        <inertial pos="0.07358 0.00628 -0.00098" quat="0.114538 0.708521 0.114352 0.686879" mass="0.442191" diaginertia="0.00104525 0.000804841 0.000404008"/>
                        <joint name="RWristPitch_joint" range="-0.9868 0.8981" actuatorfrcrange="-0.6 0.6" axis="0 1 0"/>
                        <body name="RArm_effector"/>
                        <body name="r_gripper" pos="-0.0579412 -0.0159 -0.00260997" quat="-0.0159128 0.0159146 -0.706929 -0.706926">
                          <inertial pos="0 0 0" mass="1e-12" diaginertia="1e-12 1e-12 1e-12"/>
                          <joint name="r_gripper_joint" range="0 1" actuatorfrcrange="-0.649997 0.649997" axis="1 0 0"/>
                        </body>
                        <body name="RWristPitchPillCollision_shape" pos="0.09 0 0" quat="0.499998 0.5 0.500002 0.5"/>
                        <body name="RWristPitchSphereCollision_shape" pos="0.095 0.01 -0.005"/>
                      </body>
                    </body>
                  </body>
                  <body name="RElbowYawCollision_shape" pos="0.0825 0 0.005" quat="0.499998 0.5 0.500002 0.5"/>
                </body>
              </body>
              <body name="RShoulderYawCollision_shape" pos="0.0925 0 -0.005" quat="0.499998 0.5 0.500002 0.5"/>
            </body>
          </body>
          <body name="TorsoCollision_shape" pos="0.02 0 0.0225" quat="1.76038e-12 -1.32679e-06 1 -1.32679e-06"/>
        </body>
        <body name="LHipYaw_link" pos="0.05 0.096 -0.3375">
          <inertial pos="-0.00922 -0.00167 0.042" quat="0.651585 0.26869 0.263753 0.658541" mass="0.559188" diaginertia="0.00143012 0.00111012 0.000607091"/>
          <joint name="LHipYaw_joint" range="-0.2618 0.2618" actuatorfrcrange="-25.42 25.42"/>
          <body name="LHipRoll_link">
            <inertial pos="0.00249 -0.00205 -0.00147" quat="0.498701 0.488575 -0.509802 0.502687" mass="0.714778" diaginertia="0.00101861 0.000937337 0.000547997"/>
            <joint name="LHipRoll_joint" range="-0.2618 0.5236" actuatorfrcrange="-46.6 46.6" axis="1 0 0"/>
            <body name="LHipPitch_link">
              <inertial pos="-0.02138 -0.00255 -0.14577" quat="0.963747 0.00395245 -0.266451 0.0134096" mass="4.71096" diaginertia="0.0311875 0.0311875 0.0311875"/>
              <joint name="LHipPitch_joint" range="-1.6581 0.4014" actuatorfrcrange="-46.6 46.6" axis="0 1 0"/>
              <body name="LHipPitchCollision_shape" pos="-0.005 0 -0.13" quat="0.0405912 0.705939 0.705942 0.0405914"/>
              <body name="LKneePitch_link" pos="0 0 -0.322">
                <inertial pos="-0.00415 -0.00054 -0.11011" quat="0.993423 -0.000137372 -0.114499 -0.000851308" mass="2.72291" diaginertia="0.0166178 0.0158076 0.00298689"/>
                <joint name="LKneePitch_joint" range="-0.0218 1.9722" actuatorfrcrange="-38.17 38.17" axis="0 1 0"/>
                <body name="LKneePitchCollision_shape" pos="0.01 0 -0.12" quat="0.0583238 0.704696 -0.704699 -0.0583241"/>
                <body name="LAnklePitch_link" pos="0 0 -0.29">
                  <inertial pos="0.00132 -0.00117 0.00015" quat="0.499022 0.501877 -0.501424 0.497664" mass="0.464512" diaginertia="0.000425539 0.000367336 0.00023929"/>
                  <joint name="LAnklePitch_joint" range="-0.5149 0.7505" actuatorfrcrange="-25.76 25.76" axis="0 1 0"/>
                  <body name="l_ankle">
                    <inertial pos="0.0483878 0.00120158 -0.0367645" quat="0.121111 0.63499 0.106856 0.755448" mass="1.06764" diaginertia="0.0060716 0.00584345 0.000825438"/>
                    <joint name="LAnkleRoll_joint" range="-0.3491 0.3491" actuatorfrcrange="-25.76 25.76" axis="1 0 0"/>
                    <body name="LAnkleRollCollision_shape" pos="0.055 0 -0.035" quat="0.499998 0.5 0.500002 0.5"/>
                    <body name="LFoot/FSR/CenterFront_sensor" pos="0.07498 0.01275 -0.06226"/>
                    <body name="LFoot/FSR/CenterRear_sensor" pos="0.01448 0.0145 -0.06226"/>
                    <body name="LFoot/FSR/HeelLeft_sensor" pos="-0.04602 0.017 -0.06226"/>
                    <body name="LFoot/FSR/HeelRight_sensor" pos="-0.04602 -0.017 -0.06226"/>
                    <body name="LFoot/FSR/ToeFrontLeft_sensor" pos="0.16098 0.024 -0.06226"/>
                    <body name="LFoot/FSR/ToeFrontRight_sensor" pos="0.17298 -0.023 -0.06226"/>
                    <body name="LFoot/FSR/ToeRearLeft_sensor" pos="0.11898 0.0335 -0.06226"/>
                    <body name="LFoot/FSR/ToeRearRight_sensor" pos="0.12698 -0.0315 -0.06226"/>
                    <body name="LLeg_effector" pos="0 0 -0.0651"/>
                    <body name="l_sole" pos="0 0 -0.0684"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="RHipYaw_link" pos="0.05 -0.096 -0.3375">
          <inertial pos="-0.00922 0.00167 0.042" quat="0.593119 0.305879 0.214516 0.713183" mass="0.559188" diaginertia="0.00144751 0.00109538 0.000604451"/>
          <joint name="RHipYaw_joint" range="-0.2618 0.2618" actuatorfrcrange="-25.42 25.42"/>
          <body name="RHipRoll_link">
            <inertial pos="0.00249 0.00205 -0.00147" quat="0.491808 0.495628 -0.507439 0.504959" mass="0.714778" diaginertia="0.00101862 0.000937222 0.000548098"/>
            <joint name="RHipRoll_joint" range="-0.5236 0.2618" actuatorfrcrange="-46.6 46.6" axis="1 0 0"/>
            <body name="RHipPitch_link">
              <inertial pos="-0.02138 0.00255 -0.14577" quat="0.961362 -0.00704706 -0.266549 -0.0684498" mass="4.71096" diaginertia="0.0312198 0.0312198 0.0312198"/>
              <joint name="RHipPitch_joint" range="-1.6581 0.4014" actuatorfrcrange="-46.6 46.6" axis="0 1 0"/>
              <body name="RKneePitch_link" pos="0 0 -0.322">
                <inertial pos="-0.00415 0.00054 -0.11011" quat="0.991869 -0.00621708 -0.114906 -0.0543513" mass="2.72291" diaginertia="0.0166271 0.0158062 0.00297898"/>
                <joint name="RKneePitch_joint" range="-0.0218 1.9722" actuatorfrcrange="-38.17 38.17" axis="0 1 0"/>
                <body name="RAnklePitch_link" pos="0 0 -0.29">
                  <inertial pos="0.00132 0.00117 0.00015" quat="0.496392 0.504408 -0.498442 0.500723" mass="0.464512" diaginertia="0.000425537 0.000367349 0.000239278"/>
                  <joint name="RAnklePitch_joint" range="-0.5149 0.7505" actuatorfrcrange="-25.76 25.76" axis="0 1 0"/>
                  <body name="r_ankle">
                    <inertial pos="0.0483878 -0.00120158 -0.0367645" quat="0.202133 0.616154 0.188318 0.737586" mass="1.06764" diaginertia="0.00616293 0.00575598 0.000821576"/>
                    <joint name="RAnkleRoll_joint" range="-0.3491 0.3491" actuatorfrcrange="-25.76 25.76" axis="1 0 0"/>
                    <body name="RAnkleRollCollision_shape" pos="0.055 0 -0.035" quat="0.499998 0.5 0.500002 0.5"/>
                    <body name="RFoot/FSR/CenterFront_sensor" pos="0.07498 -0.01275 -0.06226"/>
                    <body name="RFoot/FSR/CenterRear_sensor" pos="0.01448 -0.0145 -0.06226"/>
                    <body name="RFoot/FSR/HeelLeft_sensor" pos="-0.04602 0.017 -0.06226"/>
                    <body name="RFoot/FSR/HeelRight_sensor" pos="-0.04602 -0.017 -0.06226"/>
                    <body name="RFoot/FSR/ToeFrontLeft_sensor" pos="0.17298 0.023 -0.06226"/>
                    <body name="RFoot/FSR/ToeFrontRight_sensor" pos="0.16098 -0.024 -0.06226"/>
                    <body name="RFoot/FSR/ToeRearLeft_sensor" pos="0.12698 0.0315 -0.06226"/>
                    <body name="RFoot/FSR/ToeRearRight_sensor" pos="0.11898 -0.0335 -0.06226"/>
                    <body name="RLeg_effector" pos="0 0 -0.0651"/>
                    <body name="r_sole" pos="0 0 -0.0684"/>
                  </body>
                </body>
                <body name="RKneePitchCollision_shape" pos="0.01 0 -0.12" quat="0.0583238 0.704696 -0.704699 -0.0583241"/>
              </body>
              <body name="RHipPitchCollision_shape" pos="-0.005 0 -0.13" quat="0.0405912 0.705939 0.705942 0.0405914"/>
            </body>
          </body>
        </body>
        <body name="TrunkYawCollision_shape" pos="0.04 0 -0.1975" quat="1.76038e-12 -1.32679e-06 1 -1.32679e-06"/>
        <body name="Trunk_effector"/>
      </body>
    </body>
  </worldbody>
</mujoco>
