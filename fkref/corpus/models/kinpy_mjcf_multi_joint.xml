<!-- Exercises: MJCF: two hinges in one body (MuJoCo applies them in order, each about its pos in the body frame as the
     joints before it moved it), the first at an offset pos, the second at the origin, explicitly typed; and a
     body with a slide then a hinge. -->
<mujoco model="kinpy_mjcf_multi_joint">
  <compiler angle="radian"/>
  <worldbody>
    <body name="a" pos="0 0 0.2">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="first" type="hinge" axis="0 0 1" pos="0.1 0 0"/>
      <joint name="second" type="hinge" axis="0 1 0"/>
      <body name="b" pos="0.3 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="b_slide" type="slide" axis="1 0 0"/>
        <joint name="b_hinge" type="hinge" axis="0 0 1" pos="0 0.1 0"/>
        <body name="tip" pos="0.2 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
