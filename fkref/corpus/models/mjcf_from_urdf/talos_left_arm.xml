<!-- talos_left_arm: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 talos_data/talos_left_arm.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="talos">
  <compiler angle="radian"/>

  <worldbody>
    <body name="arm_left_1_link">
      <inertial pos="-0.01346 0.0913 0.04812" quat="0.567657 0.490899 -0.515501 0.413572" mass="1.42896" diaginertia="0.00582523 0.00568176 0.00153901"/>
      <body name="arm_left_2_link" pos="0.00493 0.1365 0.04673">
        <inertial pos="0.02607 0.00049 -0.05209" quat="0.973968 0.00271998 -0.226659 0.00234703" mass="1.67729" diaginertia="0.00814102 0.00793621 0.00273377"/>
        <joint name="arm_left_2_joint" range="0 2.87979" actuatorfrcrange="-22.32 22.32" damping="1" frictionloss="1" axis="1 0 0"/>
        <body name="arm_left_3_link">
          <inertial pos="0.00841 0.01428 -0.22291" quat="0.89909 -0.0780072 0.150092 0.403762" mass="1.47029" diaginertia="0.00476548 0.00418428 0.00226525"/>
          <joint name="arm_left_3_joint" range="-2.44346 2.44346" actuatorfrcrange="-17.86 17.86" damping="1" frictionloss="1"/>
          <body name="arm_left_4_link" pos="0.02 0 -0.273">
            <inertial pos="-0.00655 -0.02107 -0.02612" quat="0.508596 -0.148737 0.0533527 0.846381" mass="1.10216" diaginertia="0.00261273 0.00218209 0.000955186"/>
            <joint name="arm_left_4_joint" range="-2.35619 0" actuatorfrcrange="-17.86 17.86" damping="1" frictionloss="1" axis="0 1 0"/>
            <body name="arm_left_5_link" pos="-0.02 0 -0.2643">
              <inertial pos="-6e-05 0.00326 0.07963" quat="0.701411 0.019004 -0.0138007 0.71237" mass="1.77792" diaginertia="0.00437271 0.00349487 0.00227842"/>
              <joint name="arm_left_5_joint" range="-2.53073 2.53073" actuatorfrcrange="-3 3" damping="1" frictionloss="1"/>
              <body name="arm_left_6_link">
                <inertial pos="2e-05 -0.00197 -0.00059" quat="0 0.707107 0 0.707107" mass="0.30931" diaginertia="0.000154 0.000141 0.000107"/>
                <joint name="arm_left_6_joint" range="-1.39626 1.39626" actuatorfrcrange="-6.6 6.6" damping="1" frictionloss="1" axis="1 0 0"/>
                <body name="arm_left_7_link">
                  <inertial pos="0.007525 0.001378 -0.02463" quat="0.991797 0.127246 0.00783873 0.00930023" mass="0.308441" diaginertia="0.000309067 0.000222099 0.000172834"/>
                  <joint name="arm_left_7_joint" range="-0.698132 0.698132" actuatorfrcrange="-6.6 6.6" damping="1" frictionloss="1" axis="0 1 0"/>
                  <body name="wrist_left_ft_link" pos="0 0 -0.051" quat="-0.707107 0 0 -0.707107">
                    <inertial pos="0 0 0" mass="0.1" diaginertia="0 0 0"/>
                    <body name="wrist_left_ft_tool_link" pos="0 0 -0.012725" quat="-0.707107 0 0 0.707107">
                      <inertial pos="0 0 0" mass="0.1" diaginertia="0 0 0"/>
                      <body name="gripper_left_base_link" pos="0 0 -0.02875">
                        <inertial pos="-0.00534 0.00362 -0.02357" quat="-0.0559143 0.757863 0.0431641 0.648579" mass="0.61585" diaginertia="0.00069549 0.000522115 0.000465395"/>
                        <body name="gripper_left_motor_double_link" pos="0 0.02025 -0.03">
                          <inertial pos="0.0227 0.01781 -0.00977" quat="-0.435792 0.711216 -0.0758109 0.546361" mass="0.16889" diaginertia="0.00133245 0.00120217 0.00111337"/>
                          <joint name="gripper_left_joint" range="-1.0472 0" actuatorfrcrange="-1 1" damping="1" frictionloss="1" axis="1 0 0"/>
                        </body>
                        <body name="gripper_left_inner_double_link" pos="0 0.00525 -0.05598">
                          <inertial pos="-0.00056 0.03358 -0.01741" quat="0.628328 0.336584 0.611183 0.34405" mass="0.11922" diaginertia="0.000176364 0.000105665 9.09712e-05"/>
                          <body name="gripper_left_fingertip_1_link" pos="0.032 0.04589 -0.06553">
                            <inertial pos="0 0.0046 -0.00254" quat="0.705396 0.0491572 -0.0491572 0.705396" mass="0.0263" diaginertia="9.14005e-06 8e-06 1.85995e-06"/>
                          </body>
                          <body name="gripper_left_fingertip_2_link" pos="-0.032 0.04589 -0.06553">
                            <inertial pos="0 0.0046 -0.00254" quat="0.705396 0.0491572 -0.0491572 0.705396" mass="0.0263" diaginertia="9.14005e-06 8e-06 1.85995e-06"/>
                          </body>
                        </body>
                        <body name="gripper_left_motor_single_link" pos="0 -0.02025 -0.03">
                          <inertial pos="0.02589 -0.01284 -0.0064" quat="0.322443 0.741911 0.0926317 0.580532" mass="0.14765" diaginertia="0.000221337 0.000134932 0.000101731"/>
                        </body>
                        <body name="gripper_left_inner_single_link" pos="0 -0.00525 -0.05598">
                          <inertial pos="0 -0.03253 -0.01883" quat="0.67243 0.21872 -0.21872 0.67243" mass="0.05356" diaginertia="4.73676e-05 4.7e-05 1.16324e-05"/>
                          <body name="gripper_left_fingertip_3_link" pos="0 -0.04589 -0.06553" quat="0 0 0 1">
                            <inertial pos="0 0.0046 -0.00254" quat="0.705396 0.0491572 -0.0491572 0.705396" mass="0.0263" diaginertia="9.14005e-06 8e-06 1.85995e-06"/>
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
  </worldbody>
</mujoco>
