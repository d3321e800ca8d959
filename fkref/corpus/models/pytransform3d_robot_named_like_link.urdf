<?xml version="1.0"?>
<!-- Exercises: a robot named like one of its links, not the first <link> (robot and
     link names are separate namespaces in URDF): nothing may join the robot's name to
     a link frame. -->
<robot name="tip">
  <link name="base"/>
  <link name="mid"/>
  <link name="tip"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="mid"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <joint name="j2" type="fixed">
    <parent link="mid"/><child link="tip"/>
    <origin xyz="0.2 0 0"/>
  </joint>
</robot>
