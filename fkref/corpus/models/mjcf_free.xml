<!-- Exercises: MJCF: free joints at the top level: <freejoint>, <joint type="free"> (its pos and
     axis ignored), a free body with a pose of its own (qpos0; the pose is ignored at any
     other qpos), one inside a world frame, and children of a free body. -->
<mujoco model="mjcf_free">
  <compiler angle="radian"/>
  <worldbody>
    <body name="floater" pos="1 2 3" euler="0.3 0.2 0.1">
      <freejoint name="floater_free"/>
      <inertial pos="0.1 0 0" mass="2" diaginertia="0.01 0.01 0.01"/>
      <body name="floater_child" pos="0 0 0.4" euler="0 0.5 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="floater_hinge" axis="1 0 0"/>
      </body>
    </body>
    <body name="typed" pos="-1 0 0">
      <joint name="typed_free" type="free" pos="0.5 0.5 0.5" axis="1 0 0"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
    </body>
    <frame pos="0 -1 0" euler="0 0 1">
      <body name="framed" pos="0.5 0 0" quat="0 0 0 1">
        <freejoint/>
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      </body>
    </frame>
  </worldbody>
</mujoco>
