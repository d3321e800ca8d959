<!-- Exercises: MJCF: every orientation form on bodies and frames: quat (not unit length), axisangle
     (axis not unit), xyaxes (y not orthogonal to x), zaxis (oblique, -z: a half turn about
     x, and within 1e-8 of +z, which MuJoCo snaps to the identity), euler; and a body
     without any (the identity). -->
<mujoco model="mjcf_orientations">
  <compiler angle="radian"/>
  <worldbody>
    <body name="quat" pos="0.1 0 0" quat="2 0.4 -0.6 1">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="j_quat" axis="0 0 1"/>
      <body name="axisangle" pos="0 0.2 0" axisangle="1 2 3 0.7">
        <body name="xyaxes" pos="0 0 0.3" xyaxes="0 1 0 1 1 1">
          <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
          <joint name="j_xyaxes" axis="1 0 0"/>
          <body name="zaxis_oblique" pos="0.1 0.1 0" zaxis="1 -2 0.5"/>
          <body name="zaxis_down" pos="0.1 0 0" zaxis="0 0 -3"/>
          <body name="zaxis_nearly_up" pos="0 0.1 0" zaxis="1e-8 0 1"/>
          <body name="euler" pos="0 0 0.1" euler="0.3 -1.2 2.5"/>
          <body name="none" pos="0.05 0.05 0.05"/>
        </body>
      </body>
    </body>
    <frame pos="0 0 1" quat="0 1 0 0">
      <frame axisangle="0 1 0 -0.4">
        <body name="in_frames" pos="0.2 0 0" xyaxes="1 0 0 0 0 1">
          <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
          <joint name="j_in_frames" axis="0 1 0"/>
        </body>
      </frame>
      <frame zaxis="0 1 0" pos="0.1 0 0">
        <body name="in_zaxis_frame" euler="0.1 0.2 0.3"/>
      </frame>
    </frame>
  </worldbody>
</mujoco>
