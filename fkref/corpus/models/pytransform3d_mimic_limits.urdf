<?xml version="1.0"?>
<!-- Exercises: a mimic joint whose own <limit> is narrower than its master's range
     times its multiplier. The mimic's value is multiplier * master + offset (URDF);
     its limits must not clip that value. -->
<robot name="pytransform3d_mimic_limits">
  <link name="base"/>
  <link name="master"/>
  <link name="follower"/>
  <joint name="master_joint" type="revolute">
    <parent link="base"/><child link="master"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <joint name="follower_joint" type="revolute">
    <parent link="base"/><child link="follower"/>
    <origin xyz="0.1 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="10" velocity="1"/>
    <mimic joint="master_joint" multiplier="2" offset="0.1"/>
  </joint>
</robot>
