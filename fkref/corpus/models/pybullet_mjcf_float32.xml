<!-- Exercises: PyBullet (MJCF): numbers that float32 cannot hold (0.1, 0.3, a quat and an axis of
     such numbers). PyBullet's MJCF importer parses every vector into a float array
     (btArray<float> in parseVector3 and parseVector4): body pos and quat and joint pos
     and axis are rounded to float32 (errors ~1e-8 m), where MuJoCo reads float64. -->
<mujoco model="pybullet_mjcf_float32">
  <compiler angle="radian"/>
  <worldbody>
    <body name="a" pos="0.1 0.2 0.3" quat="0.9 0.1 0.3 0.2">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="j1" type="hinge" axis="0.6 0.8 0" pos="0.1 0 0"/>
      <body name="b" pos="0.7 0.1 0.3">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="j2" type="slide" axis="0 0.6 0.8"/>
      </body>
    </body>
  </worldbody>
</mujoco>
