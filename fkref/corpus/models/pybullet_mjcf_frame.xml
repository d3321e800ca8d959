<!-- Exercises: PyBullet (MJCF): a <frame> holding a body. PyBullet's MJCF importer does not know
     <frame> ("unknown field 'frame'") and drops it with what is in it: 'b' is missing. -->
<mujoco model="pybullet_mjcf_frame">
  <compiler angle="radian"/>
  <worldbody>
    <body name="a" pos="0 0 0.5">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="ja" type="hinge" axis="0 1 0"/>
      <frame pos="0.5 0 0">
        <body name="b">
          <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
          <joint name="jb" type="hinge" axis="0 1 0"/>
        </body>
      </frame>
    </body>
  </worldbody>
</mujoco>
