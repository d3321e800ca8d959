<!-- Exercises: MJCF: ball joints: at the body origin, at an offset pos (a rotation about the
     anchor), with a range (which bounds nothing kinematic), an axis (ignored), after a
     slide in the same body, and nested. -->
<mujoco model="mjcf_ball">
  <worldbody>
    <body name="a" pos="0 0 1" euler="10 20 30">
      <inertial pos="0 0 -0.1" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="ball_origin" type="ball" range="0 60" axis="1 0 0"/>
      <body name="b" pos="0 0 -0.3">
        <inertial pos="0 0 -0.1" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="ball_offset" type="ball" pos="0.05 0 0.3"/>
        <body name="c" pos="0.1 0 -0.3">
          <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
          <joint name="slide_before_ball" type="slide" axis="0 0 1"/>
          <joint name="ball_after_slide" type="ball" pos="0 0.1 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
