<!-- ur3_joint_limited_robot: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 ur_description/ur3_joint_limited_robot.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="ur3">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_link">
      <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="2" diaginertia="0.005625 0.00305317 0.00305317"/>
      <body name="shoulder_link" pos="0 0 0.1519">
        <inertial pos="0 0 0" mass="2" diaginertia="0.00809316 0.00809316 0.005625"/>
        <joint name="shoulder_pan_joint" range="-3.14159 3.14159" actuatorfrcrange="-330 330"/>
        <body name="upper_arm_link" pos="0 0.1198 0" quat="0.707107 0 0.707107 0">
          <inertial pos="0 0 0.121825" mass="3.42" diaginertia="0.0217285 0.0217285 0.00961875"/>
          <joint name="shoulder_lift_joint" range="-3.14159 3.14159" actuatorfrcrange="-330 330" axis="0 1 0"/>
          <body name="forearm_link" pos="0 -0.0925 0.24365">
            <inertial pos="0 0 0.106625" mass="1.26" diaginertia="0.00654681 0.00654681 0.00354375"/>
            <joint name="elbow_joint" range="-3.14159 3.14159" actuatorfrcrange="-150 150" axis="0 1 0"/>
            <body name="wrist_1_link" pos="0 0 0.21325" quat="0.707107 0 0.707107 0">
              <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.8" diaginertia="0.00225 0.002085 0.002085"/>
              <joint name="wrist_1_joint" range="-3.14159 3.14159" actuatorfrcrange="-54 54" axis="0 1 0"/>
              <body name="wrist_2_link" pos="0 0.08505 0">
                <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.8" diaginertia="0.00225 0.002085 0.002085"/>
                <joint name="wrist_2_joint" range="-3.14159 3.14159" actuatorfrcrange="-54 54"/>
                <body name="wrist_3_link" pos="0 0 0.08535">
                  <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.35" diaginertia="0.000984375 0.000912187 0.000912187"/>
                  <joint name="wrist_3_joint" range="-3.14159 3.14159" actuatorfrcrange="-54 54" axis="0 1 0"/>
                  <body name="ee_link" pos="0 0.0819 0" quat="0.707107 0 0 0.707107">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                  <body name="tool0" pos="0 0.0819 0" quat="0.707107 -0.707107 0 0">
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
