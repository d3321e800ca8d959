<!-- Exercises: PyBullet (MJCF): a joint limited by the top-level default whose range also comes from
     the default. PyBullet's MJCF importer reads <default><joint limited> but not its
     range, then splits the joint's own missing range attribute (a null string): the
     process aborts (std::logic_error, SIGABRT), as on dm_control's point_mass and dog.
     MuJoCo limits the joint to the default's range. -->
<mujoco model="pybullet_mjcf_limited_no_range">
  <compiler angle="radian"/>
  <default>
    <joint limited="true" range="-1 1"/>
  </default>
  <worldbody>
    <body name="a" pos="0 0 0.5">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="j" type="hinge" axis="0 1 0"/>
    </body>
  </worldbody>
</mujoco>
