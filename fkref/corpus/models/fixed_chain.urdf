<?xml version="1.0"?>
<!-- Exercises: chains of fixed joints (frames an engine may fuse into their parent,
     as MuJoCo's fusestatic does), between and after moving joints. -->
<robot name="fixed_chain">
  <link name="base"/>
  <link name="mount"/>
  <link name="adapter"/>
  <link name="arm"/>
  <link name="flange"/>
  <link name="tool"/>
  <link name="tcp"/>
  <joint name="mount_joint" type="fixed">
    <parent link="base"/><child link="mount"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.2"/>
  </joint>
  <joint name="adapter_joint" type="fixed">
    <parent link="mount"/><child link="adapter"/>
    <origin xyz="0 0.05 0" rpy="0.1 0 0"/>
  </joint>
  <joint name="arm_joint" type="revolute">
    <parent link="adapter"/><child link="arm"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <joint name="flange_joint" type="fixed">
    <parent link="arm"/><child link="flange"/>
    <origin xyz="0.3 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="flange"/><child link="tool"/>
    <origin xyz="0 0 0.05"/>
  </joint>
  <joint name="tcp_joint" type="fixed">
    <parent link="tool"/><child link="tcp"/>
    <origin xyz="0 0 0.1" rpy="0 0 3.141592653589793"/>
  </joint>
</robot>
