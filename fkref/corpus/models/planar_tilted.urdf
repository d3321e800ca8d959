<?xml version="1.0"?>
<!-- Exercises: a planar joint whose axis (the plane's normal) is tilted away from z, and
     a revolute joint after it. The plane's basis is fkref.spatial.plane_basis(axis). -->
<robot name="planar_tilted">
  <link name="base"/>
  <link name="slider"/>
  <link name="arm"/>
  <joint name="plane_joint" type="planar">
    <parent link="base"/><child link="slider"/>
    <origin xyz="0 0 0.1" rpy="0.2 0 0"/>
    <axis xyz="0.6 0 0.8"/>
  </joint>
  <joint name="arm_joint" type="revolute">
    <parent link="slider"/><child link="arm"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
</robot>
