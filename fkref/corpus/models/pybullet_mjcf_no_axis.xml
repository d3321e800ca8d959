<!-- Exercises: PyBullet (MJCF): joints without an axis and without defaults. MuJoCo's default axis
     is z (0 0 1); PyBullet's MJCF importer turns and slides them along x (its parseJoint
     default, "joint without axis attribute"). -->
<mujoco model="pybullet_mjcf_no_axis">
  <compiler angle="radian"/>
  <worldbody>
    <body name="a" pos="0 0 0.5">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="hinge" type="hinge"/>
      <body name="b" pos="0.5 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="slide" type="slide"/>
      </body>
    </body>
  </worldbody>
</mujoco>
