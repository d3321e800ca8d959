<!-- Exercises: MJCF: MuJoCo's default angle unit, degrees (no <compiler angle>): euler, axisangle,
     a hinge's range and ref are in degrees, a slide's in metres; qpos stays in radians. -->
<mujoco model="mjcf_angle_degree">
  <worldbody>
    <body name="base" pos="0 0 0.5" euler="0 0 30">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="hinge_limited" axis="0 0 1" range="-90 120" ref="15"/>
      <body name="arm" pos="0.4 0 0" axisangle="1 0 0 90">
        <inertial pos="0.2 0 0" mass="0.5" diaginertia="0.01 0.01 0.01"/>
        <joint name="hinge_free_turning" axis="0 1 0" ref="-45"/>
        <body name="slider" pos="0.3 0 0" euler="90 90 0">
          <inertial pos="0 0 0.1" mass="0.2" diaginertia="0.001 0.001 0.001"/>
          <joint name="slide_limited" type="slide" axis="1 0 0" range="-0.2 0.4" ref="0.1"/>
          <body name="tip" pos="0 0 0.2" euler="0 90 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
