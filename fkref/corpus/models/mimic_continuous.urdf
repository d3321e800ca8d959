<?xml version="1.0"?>
<!-- Exercises: a mimic of a continuous joint with a non-integer multiplier (1.5), to be
     driven beyond +-pi: the follower must turn 1.5 times the master's full angle, which
     an engine that stores the master as (cos, sin) cannot recover. Found by fkref's
     random-model search against Pinocchio. -->
<robot name="mimic_continuous">
  <link name="base"/>
  <link name="wheel"/>
  <link name="follower"/>
  <joint name="wheel_joint" type="continuous">
    <parent link="base"/><child link="wheel"/>
    <axis xyz="1 0 0"/>
  </joint>
  <joint name="wheel_mimic_joint" type="continuous">
    <parent link="base"/><child link="follower"/>
    <origin xyz="0 0.2 0"/>
    <axis xyz="1 0 0"/>
    <mimic joint="wheel_joint" multiplier="1.5"/>
  </joint>
</robot>
