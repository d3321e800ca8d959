<!-- Exercises: MJCF: two unnamed joints (fkref names them after MuJoCo's ids, joint#0 and joint#1) in named bodies,
     explicitly typed. A reader that gives every unnamed joint one name drives both by one value. -->
<mujoco model="kinpy_mjcf_unnamed_joints">
  <compiler angle="radian"/>
  <worldbody>
    <body name="a" pos="0 0 0.2">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint type="hinge" axis="0 0 1"/>
      <body name="b" pos="0.3 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint type="hinge" axis="0 1 0"/>
        <body name="tip" pos="0.2 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
