<!-- Exercises: MJCF: <compiler angle="radian">: euler, axisangle, a hinge's range and ref in
     radians (the same model as mjcf_angle_degree, its angles converted). -->
<mujoco model="mjcf_angle_radian">
  <compiler angle="radian"/>
  <worldbody>
    <body name="base" pos="0 0 0.5" euler="0 0 0.5235987755982988">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="hinge_limited" axis="0 0 1" range="-1.5707963267948966 2.0943951023931953" ref="0.2617993877991494"/>
      <body name="arm" pos="0.4 0 0" axisangle="1 0 0 1.5707963267948966">
        <inertial pos="0.2 0 0" mass="0.5" diaginertia="0.01 0.01 0.01"/>
        <joint name="hinge_free_turning" axis="0 1 0" ref="-0.7853981633974483"/>
        <body name="slider" pos="0.3 0 0" euler="1.5707963267948966 1.5707963267948966 0">
          <inertial pos="0 0 0.1" mass="0.2" diaginertia="0.001 0.001 0.001"/>
          <joint name="slide_limited" type="slide" axis="1 0 0" range="-0.2 0.4" ref="0.1"/>
          <body name="tip" pos="0 0 0.2" euler="0 1.5707963267948966 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
