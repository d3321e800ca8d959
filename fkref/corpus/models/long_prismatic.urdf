<?xml version="1.0"?>
<!-- Exercises: prismatic joints with large travel (+-100 m), then rotation at the end,
     where float32 origins or careless scaling lose millimetres. -->
<robot name="long_prismatic">
  <link name="rail"/>
  <link name="carriage"/>
  <link name="mast"/>
  <link name="head"/>
  <joint name="rail_joint" type="prismatic">
    <parent link="rail"/><child link="carriage"/>
    <axis xyz="1 0 0"/>
    <limit lower="-100" upper="100" effort="10" velocity="1"/>
  </joint>
  <joint name="mast_joint" type="prismatic">
    <parent link="carriage"/><child link="mast"/>
    <origin xyz="0 0 0.5" rpy="0 0 0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="50" effort="10" velocity="1"/>
  </joint>
  <joint name="head_joint" type="revolute">
    <parent link="mast"/><child link="head"/>
    <origin xyz="0.2 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
</robot>
