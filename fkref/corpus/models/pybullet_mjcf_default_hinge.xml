<!-- Exercises: PyBullet (MJCF): a joint without a type attribute, MuJoCo's default hinge. PyBullet's
     MJCF importer makes no joint of it ("expected 'type' attribute for joint"): the link
     it made for the joint is left a second root, and 'arm' and 'tip' below it are
     dropped (its body has the massless root link alone). The elbow's type is written. -->
<mujoco model="pybullet_mjcf_default_hinge">
  <compiler angle="radian"/>
  <worldbody>
    <body name="arm" pos="0 0 0.5">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="shoulder" axis="0 1 0"/>
      <body name="tip" pos="0.5 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="elbow" type="hinge" axis="0 1 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
