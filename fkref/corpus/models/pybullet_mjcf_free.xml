<!-- Exercises: PyBullet (MJCF): a top-level <freejoint> (an element PyBullet's MJCF importer does
     not know) on a body whose <inertial> is off its frame and turned, with a hinge and
     a slide below it. PyBullet makes the body its floating base; the adapter sets the
     base's centre of mass so that the body frame takes the free joint's pose, and the
     other joints to qpos - ref: it agrees. Every number is exact in float32. -->
<mujoco model="pybullet_mjcf_free">
  <compiler angle="radian"/>
  <worldbody>
    <body name="floater" pos="0.5 0.25 1" quat="0.5 0.5 0.5 0.5">
      <freejoint name="free"/>
      <inertial pos="0.25 0 0.125" quat="0.5 -0.5 0.5 0.5" mass="2" diaginertia="0.01 0.01 0.01"/>
      <body name="arm" pos="0 0 0.5">
        <inertial pos="0.125 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="hinge" type="hinge" axis="0 1 0" pos="0 0 0.25" ref="0.5"/>
        <body name="hand" pos="0.5 0 0">
          <inertial pos="0 0 0.125" mass="0.5" diaginertia="0.01 0.01 0.01"/>
          <joint name="slide" type="slide" axis="1 0 0" ref="0.25"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
