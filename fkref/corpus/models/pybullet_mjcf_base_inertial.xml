<!-- Exercises: PyBullet (MJCF): a top-level body without joints (welded to the world) whose
     <inertial> is off its frame and turned. PyBullet's MJCF importer makes it the base
     and places the base's centre of mass at the body's pos and quat
     (ConvertURDF2Bullet: setBaseWorldTransform(linkTransformInWorldSpace), for MJCF
     without the local inertial frame): the body frame, and 'arm' below it, are off by
     the inverse of the inertial pose. -->
<mujoco model="pybullet_mjcf_base_inertial">
  <compiler angle="radian"/>
  <worldbody>
    <body name="base" pos="0 0 0.5">
      <inertial pos="0.25 0 0" quat="0.5 0.5 0.5 0.5" mass="1" diaginertia="0.01 0.01 0.01"/>
      <body name="arm" pos="0.5 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="j" type="hinge" axis="0 1 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
