<?xml version="1.0"?>
<!-- Exercises: revolute and prismatic joints whose limits exclude 0 (as panda_joint4's,
     [-3.07, -0.07], and many knees), so the neutral configuration lies outside them.
     Limits do not change FK: the joint at q is at q, inside its limits or not. -->
<robot name="pytransform3d_limits_exclude_zero">
  <link name="base"/>
  <link name="knee"/>
  <link name="slide"/>
  <joint name="knee_joint" type="revolute">
    <parent link="base"/><child link="knee"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.7" upper="-0.9" effort="10" velocity="1"/>
  </joint>
  <joint name="slide_joint" type="prismatic">
    <parent link="base"/><child link="slide"/>
    <origin xyz="0.1 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.2" upper="0.4" effort="10" velocity="1"/>
  </joint>
</robot>
