<!-- Exercises: PyBullet (MJCF): a slide whose axis is not unit length (0 0 2). MuJoCo normalizes
     every axis; PyBullet moves the slide by q * |axis| (btMultiBody::setupPrismatic
     takes the axis as given), as it does with a URDF prismatic axis. The hinge's
     non-unit axis is normalized by PyBullet too, and agrees. -->
<mujoco model="pybullet_mjcf_slide_axis">
  <compiler angle="radian"/>
  <worldbody>
    <body name="a" pos="0 0 0.5">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="hinge" type="hinge" axis="0 2 0"/>
      <body name="b" pos="0.5 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="slide" type="slide" axis="0 0 2"/>
      </body>
    </body>
  </worldbody>
</mujoco>
