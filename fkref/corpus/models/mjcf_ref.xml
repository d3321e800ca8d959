<!-- Exercises: MJCF: ref on hinge (degrees) and slide joints: qpos0 is ref, where the body sits at
     its written pose; a hinge at pos with ref (about the axis through pos); a slide
     with pos (which MuJoCo ignores) and ref. Left out of a configuration, a joint takes
     its ref. -->
<mujoco model="mjcf_ref">
  <worldbody>
    <body name="a" pos="0 0 0.2">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="hinge_ref" axis="0 0 1" ref="30"/>
      <body name="b" pos="0.3 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="hinge_pos_ref" axis="0 1 0" pos="0.1 0.2 0" ref="-60" range="-90 90"/>
        <body name="c" pos="0 0 0.3" euler="20 0 0">
          <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
          <joint name="slide_pos_ref" type="slide" axis="1 1 0" pos="0.5 0.5 0.5" ref="0.25"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
