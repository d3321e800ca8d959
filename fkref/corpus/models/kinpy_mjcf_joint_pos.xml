<!-- Exercises: MJCF: a hinge at an offset pos (MuJoCo turns the body about the axis through pos: the body frame stays
     put at qpos 0 and swings about pos, T = T_body0 Trans(pos) Rot(q) Trans(-pos)) and a slide with a pos
     (which MuJoCo ignores), typed explicitly, no ref. An engine that places the joint frame at pos and the
     body there (Trans(pos) without Trans(-pos)) moves the body, and perhaps its children, by pos. -->
<mujoco model="kinpy_mjcf_joint_pos">
  <compiler angle="radian"/>
  <worldbody>
    <body name="a" pos="0 0 0.2">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="hinge_pos" type="hinge" axis="0 0 1" pos="0.1 0.2 0"/>
      <body name="b" pos="0.3 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="slide_pos" type="slide" axis="1 0 0" pos="0 0.3 0.1"/>
        <body name="tip" pos="0.2 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
