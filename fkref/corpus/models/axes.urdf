<?xml version="1.0"?>
<!-- Exercises: non-unit axes (revolute and prismatic, which must be normalized: a
     prismatic joint moves q metres, not q * |axis|) and missing axes (URDF: x). -->
<robot name="axes">
  <link name="base"/>
  <link name="l1"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="l4"/>
  <link name="l5"/>
  <joint name="long_axis_revolute" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 3"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <joint name="long_axis_prismatic" type="prismatic">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0.1 0 0"/>
    <axis xyz="0 2 2"/>
    <limit lower="-0.5" upper="0.5" effort="10" velocity="1"/>
  </joint>
  <joint name="short_axis_continuous" type="continuous">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0 0.1 0"/>
    <axis xyz="0.1 0.2 0.2"/>
  </joint>
  <joint name="missing_axis_revolute" type="revolute">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.7"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <joint name="missing_axis_prismatic" type="prismatic">
    <parent link="l4"/><child link="l5"/>
    <origin xyz="0 0.1 0"/>
    <limit lower="-0.5" upper="0.5" effort="10" velocity="1"/>
  </joint>
</robot>
