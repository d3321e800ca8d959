<?xml version="1.0"?>
<!-- Exercises: a mimic joint whose master comes after a floating joint in the file, so
     among a reader's actuated joints the master's index and its coordinates' index
     differ (yourdfpy reads the master's value at the joint index: the wrong entry).
     Found by `fkref check` on a hand-written model. -->
<robot name="floating_then_mimic">
  <link name="base"/>
  <link name="free"/>
  <link name="a"/>
  <link name="b"/>
  <joint name="free_joint" type="floating">
    <parent link="base"/><child link="free"/>
    <origin xyz="0 0 0.5"/>
  </joint>
  <joint name="master_joint" type="revolute">
    <parent link="base"/><child link="a"/>
    <origin xyz="0.2 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="mimic_joint" type="revolute">
    <parent link="base"/><child link="b"/>
    <origin xyz="-0.2 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
    <mimic joint="master_joint" multiplier="2"/>
  </joint>
</robot>
