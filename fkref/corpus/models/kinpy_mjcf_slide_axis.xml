<!-- Exercises: MJCF: a slide and a hinge whose axes are not unit length (MuJoCo normalizes them: a slide moves qpos
     metres). A reader that moves a slide by qpos * axis as written moves it twice as far here. -->
<mujoco model="kinpy_mjcf_slide_axis">
  <compiler angle="radian"/>
  <worldbody>
    <body name="carriage" pos="0 0 0.2">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="long_slide" type="slide" axis="0 0 2" range="-0.5 0.5"/>
      <body name="arm" pos="0.2 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="long_hinge" type="hinge" axis="0 3 0"/>
        <body name="tip" pos="0.2 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
