<!-- Exercises: MJCF: bodies oriented by euler (in degrees, the compiler's default unit, and its default eulerseq xyz),
     axisangle, xyaxes and zaxis, each on a body with an explicitly typed hinge, and a body by quat (not unit
     length, which MuJoCo normalizes). A reader that takes only quat leaves the others unrotated. -->
<mujoco model="kinpy_mjcf_orientations">
  <worldbody>
    <body name="by_euler" pos="0 0 0.2" euler="20 -30 40">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="j_euler" type="hinge" axis="0 0 1"/>
      <body name="by_axisangle" pos="0.2 0 0" axisangle="1 1 0 50">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="j_axisangle" type="hinge" axis="0 1 0"/>
        <body name="by_xyaxes" pos="0 0.2 0" xyaxes="0 1 0 -1 0 1">
          <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
          <joint name="j_xyaxes" type="hinge" axis="1 0 0"/>
          <body name="by_zaxis" pos="0 0 0.2" zaxis="1 -1 1">
            <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
            <joint name="j_zaxis" type="hinge" axis="0 0 1"/>
            <body name="by_quat" pos="0.1 0 0" quat="2 0.4 -0.6 1">
              <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
              <joint name="j_quat" type="hinge" axis="1 0 0"/>
              <body name="tip" pos="0 0.1 0"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
