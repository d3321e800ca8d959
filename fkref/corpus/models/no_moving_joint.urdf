<?xml version="1.0"?>
<!-- Exercises: a robot with no moving joint at all (nq = 0): fixed joints only. -->
<robot name="no_moving_joint">
  <link name="base"/>
  <link name="sensor"/>
  <link name="camera"/>
  <joint name="sensor_joint" type="fixed">
    <parent link="base"/><child link="sensor"/>
    <origin xyz="0.1 0 0.2" rpy="0 0.5 0"/>
  </joint>
  <joint name="camera_joint" type="fixed">
    <parent link="sensor"/><child link="camera"/>
    <origin xyz="0 0 0.05" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
</robot>
