<?xml version="1.0"?>
<!-- Exercises: a floating joint inside the tree (not at the root), below a revolute
     joint, with a revolute child after it. -->
<robot name="floating_inside">
  <link name="base"/>
  <link name="arm"/>
  <link name="free_body"/>
  <link name="free_arm"/>
  <joint name="arm_joint" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <joint name="free_joint" type="floating">
    <parent link="arm"/><child link="free_body"/>
    <origin xyz="0.5 0 0" rpy="0 0.3 0"/>
  </joint>
  <joint name="free_arm_joint" type="revolute">
    <parent link="free_body"/><child link="free_arm"/>
    <origin xyz="0 0.2 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
</robot>
