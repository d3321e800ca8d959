<!-- ur10_robot: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 ur_description/ur10_robot.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="ur10">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_link">
      <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="4" diaginertia="0.01125 0.00610633 0.00610633"/>
      <body name="shoulder_link" pos="0 0 0.1273">
        <inertial pos="0 0 0" mass="7.778" diaginertia="0.0314743 0.0314743 0.0218756"/>
        <joint name="shoulder_pan_joint" range="-6.28319 6.28319" actuatorfrcrange="-330 330"/>
        <body name="upper_arm_link" pos="0 0.220941 0" quat="0.707107 0 0.707107 0">
          <inertial pos="0 0 0.306" mass="12.93" diaginertia="0.421754 0.421754 0.0363656"/>
          <joint name="shoulder_lift_joint" range="-6.28319 6.28319" actuatorfrcrange="-330 330" axis="0 1 0"/>
          <body name="forearm_link" pos="0 -0.1719 0.612">
            <inertial pos="0 0 0.28615" mass="3.87" diaginertia="0.11107 0.11107 0.0108844"/>
            <joint name="elbow_joint" range="-3.14159 3.14159" actuatorfrcrange="-150 150" axis="0 1 0"/>
            <body name="wrist_1_link" pos="0 0 0.5723" quat="0.707107 0 0.707107 0">
              <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="1.96" diaginertia="0.0055125 0.00510825 0.00510825"/>
              <joint name="wrist_1_joint" range="-6.28319 6.28319" actuatorfrcrange="-54 54" axis="0 1 0"/>
              <body name="wrist_2_link" pos="0 0.1149 0">
                <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="1.96" diaginertia="0.0055125 0.00510825 0.00510825"/>
                <joint name="wrist_2_joint" range="-6.28319 6.28319" actuatorfrcrange="-54 54"/>
                <body name="wrist_3_link" pos="0 0 0.1157">
                  <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.202" diaginertia="0.000568125 0.000526462 0.000526462"/>
                  <joint name="wrist_3_joint" range="-6.28319 6.28319" actuatorfrcrange="-54 54" axis="0 1 0"/>
                  <body name="ee_link" pos="0 0.0922 0" quat="0.707107 0 0 0.707107">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                  <body name="tool0" pos="0 0.0922 0" quat="0.707107 -0.707107 0 0">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="base" quat="0 0 0 -1">
        <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
