<!-- Exercises: MJCF: unnamed bodies and joints, named after MuJoCo's ids (body#3, joint#2): ids
     depth-first in document order through frames, a body's joints before its children's,
     an empty name as no name; mixed with named ones. -->
<mujoco model="mjcf_unnamed">
  <compiler angle="radian"/>
  <worldbody>
    <body pos="0 0 0.1">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint axis="1 0 0"/>
      <frame pos="0 0.1 0">
        <body pos="0.1 0 0">
          <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
          <joint name="named_joint" axis="0 1 0"/>
          <body name="" pos="0 0 0.1"/>
        </body>
      </frame>
      <body name="named_body" pos="0 0 0.3">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="" axis="0 0 1" pos="0.1 0 0"/>
        <joint type="slide" axis="1 0 0"/>
      </body>
      <joint axis="0 1 0"/>
    </body>
    <body pos="1 0 0">
      <freejoint/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
    </body>
  </worldbody>
</mujoco>
