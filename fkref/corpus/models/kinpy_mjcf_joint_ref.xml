<!-- Exercises: MJCF: a hinge's and a slide's ref (qpos0: where the body sits at its written pose; MuJoCo moves a body by
     qpos - ref), written in degrees for the hinge (the compiler's default angle unit), each joint at the body
     origin (no pos) and typed explicitly. An engine that moves by qpos, ignoring ref, turns a by 30 degrees and
     shifts b by 0.1 m at qpos0, and moves every link after them with them. -->
<mujoco model="kinpy_mjcf_joint_ref">
  <worldbody>
    <body name="a" pos="0 0 0.2">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="hinge_ref" type="hinge" axis="0 0 1" ref="30"/>
      <body name="b" pos="0.3 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="slide_ref" type="slide" axis="1 0 0" ref="0.1"/>
        <body name="tip" pos="0.2 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
