<!-- Exercises: MJCF: two unnamed bodies (fkref names them after MuJoCo's ids, body#1 and body#3), one moved by a named
     hinge, one fixed, among named ones. MuJoCo's compiled model names both "": an engine that names its frames
     after MjModel's body names gives the two one name. -->
<mujoco model="pytorch_kinematics_unnamed_bodies">
  <compiler angle="radian"/>
  <worldbody>
    <body pos="0 0 0.1">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="first" type="hinge" axis="1 0 0"/>
      <body name="middle" pos="0 0 0.3">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="second" type="hinge" axis="0 1 0"/>
        <body pos="0.2 0 0">
          <body name="tip" pos="0.1 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
