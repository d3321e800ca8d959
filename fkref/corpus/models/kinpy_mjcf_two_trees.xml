<!-- Exercises: MJCF: two bodies directly in <worldbody>, each the root of its own tree (MuJoCo's world body is the
     root of both). A reader that starts its chain at the first of them leaves the second tree out. -->
<mujoco model="kinpy_mjcf_two_trees">
  <compiler angle="radian"/>
  <worldbody>
    <body name="first" pos="0 0 0.2">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="j_first" type="hinge" axis="0 0 1"/>
      <body name="first_tip" pos="0.2 0 0"/>
    </body>
    <body name="second" pos="1 0 0.2">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="j_second" type="hinge" axis="0 1 0"/>
      <body name="second_tip" pos="0 0 0.2"/>
    </body>
  </worldbody>
</mujoco>
