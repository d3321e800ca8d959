<?xml version="1.0"?>
<!-- Exercises: mimic joints with multiplier and offset, a chain of mimics
     (finger_c follows finger_b, which follows finger_a), a prismatic mimic of a
     revolute, and a mimic whose master comes later in the file. -->
<robot name="mimic_chain">
  <link name="palm"/>
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <link name="slider"/>
  <link name="late"/>
  <joint name="slider_joint" type="prismatic">
    <parent link="palm"/><child link="slider"/>
    <origin xyz="0 0.1 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
    <mimic joint="finger_a" multiplier="0.05" offset="0.01"/>
  </joint>
  <joint name="finger_a" type="revolute">
    <parent link="palm"/><child link="a"/>
    <origin xyz="0.1 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <joint name="finger_b" type="revolute">
    <parent link="a"/><child link="b"/>
    <origin xyz="0.05 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/>
    <mimic joint="finger_a" multiplier="1.5" offset="0.2"/>
  </joint>
  <joint name="finger_c" type="revolute">
    <parent link="b"/><child link="c"/>
    <origin xyz="0.04 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/>
    <mimic joint="finger_b" multiplier="-0.5"/>
  </joint>
  <joint name="late_joint" type="continuous">
    <parent link="palm"/><child link="late"/>
    <origin xyz="-0.1 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
</robot>
