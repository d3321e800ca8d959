<!-- Exercises: MJCF, for Drake: a body inside a <frame>. By MuJoCo's semantics the frame only
     places what it holds: "in_frame" hangs from "base", 0.5 m along its x axis. Drake's
     MJCF parser ignores the <frame> and everything in it (it warns "The tag 'frame' ...
     is currently unsupported and will be ignored"): "in_frame" and its 1 kg are missing,
     so its pose and Jacobians are not provided and the centre of mass is off. -->
<mujoco model="drake_frame">
  <compiler angle="radian"/>
  <worldbody>
    <body name="base">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="hinge" axis="0 0 1"/>
      <frame pos="0.5 0 0">
        <body name="in_frame">
          <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        </body>
      </frame>
    </body>
  </worldbody>
</mujoco>
