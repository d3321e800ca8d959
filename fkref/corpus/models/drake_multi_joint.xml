<!-- Exercises: MJCF, for Drake: two hinges in one body placed away from its parent (pos). By
     MuJoCo's semantics every joint of a body is in the body's frame, applied in order:
     hinge "first" turns the body about the z axis through the body origin (1 0 0 in the
     world). Drake's MJCF parser (ParseBody) puts each joint but the last between dummy
     bodies at the parent's frame, so "first" turns the body about the world's z axis
     through the world origin: at first = 0.5 "tip" is 0.49 m off. -->
<mujoco model="drake_multi_joint">
  <compiler angle="radian"/>
  <worldbody>
    <body name="tip" pos="1 0 0">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="first" axis="0 0 1"/>
      <joint name="second" axis="0 1 0"/>
    </body>
  </worldbody>
</mujoco>
