<!-- Exercises: PyBullet (MJCF): two top-level bodies. PyBullet's MJCF importer makes one multibody
     per top-level body (parseRootLevel), and the adapter cannot join them into one
     model. -->
<mujoco model="pybullet_mjcf_two_bodies">
  <compiler angle="radian"/>
  <worldbody>
    <body name="left" pos="0 0.5 0.5">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="left_hinge" type="hinge" axis="0 1 0"/>
    </body>
    <body name="right" pos="0 -0.5 0.5">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="right_hinge" type="hinge" axis="0 1 0"/>
    </body>
  </worldbody>
</mujoco>
