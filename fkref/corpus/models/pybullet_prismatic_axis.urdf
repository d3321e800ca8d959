<?xml version="1.0"?>
<!-- Exercises: a prismatic joint with a non-unit axis (0 0 2): URDF moves the child q
     metres along the normalized axis, not q * |axis| (PyBullet does the latter). -->
<robot name="pybullet_prismatic_axis">
  <link name="base"/>
  <link name="slider"/>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="slider"/>
    <axis xyz="0 0 2"/>
    <limit lower="-0.5" upper="0.5" effort="10" velocity="1"/>
  </joint>
</robot>
