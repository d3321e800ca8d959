<!-- Exercises: PyBullet (MJCF): unnamed bodies and joints (fkref's body#ID and joint#ID, MuJoCo's
     ids). PyBullet's MJCF importer names an unnamed body link<model>_<n> (its creation
     count) and an unnamed joint joint<uid>_<link>_<n> (a process-wide counter); the
     adapter replays the count and maps each joint by the link made for it: it agrees.
     Every number is exact in float32. -->
<mujoco model="pybullet_mjcf_unnamed">
  <compiler angle="radian"/>
  <worldbody>
    <body pos="0 0 0.5">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint type="hinge" axis="1 0 0"/>
      <body pos="0.5 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="named" type="hinge" axis="0 1 0"/>
        <body pos="0 0 0.25"/>
      </body>
      <body name="named_body" pos="0 0.5 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint type="slide" axis="0 0 1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
