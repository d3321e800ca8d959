<?xml version="1.0"?>
<!-- Exercises: revolute, continuous, prismatic and fixed joints on three branches from
     the root (a root with several children), with origins off every axis. -->
<robot name="joint_types">
  <link name="base"/>
  <link name="rev"/>
  <link name="cont"/>
  <link name="slide"/>
  <link name="slide_tip"/>
  <link name="rev_tip"/>
  <joint name="rev_joint" type="revolute">
    <parent link="base"/><child link="rev"/>
    <origin xyz="0.1 0.2 0.3" rpy="0.3 -0.2 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <joint name="rev_tip_joint" type="fixed">
    <parent link="rev"/><child link="rev_tip"/>
    <origin xyz="0.4 0 0" rpy="0 0 0.5"/>
  </joint>
  <joint name="cont_joint" type="continuous">
    <parent link="base"/><child link="cont"/>
    <origin xyz="-0.2 0.1 0" rpy="1.0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="slide_joint" type="prismatic">
    <parent link="base"/><child link="slide"/>
    <origin xyz="0 -0.3 0.2" rpy="0 0.4 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="10" velocity="1"/>
  </joint>
  <joint name="slide_tip_joint" type="revolute">
    <parent link="slide"/><child link="slide_tip"/>
    <origin xyz="0 0 0.25"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
</robot>
