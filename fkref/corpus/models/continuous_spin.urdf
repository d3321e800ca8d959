<?xml version="1.0"?>
<!-- Exercises: continuous joints (no limits), for configurations far beyond +-pi, and a
     continuous joint carrying a <limit> with effort only (lower/upper do not apply). -->
<robot name="continuous_spin">
  <link name="base"/>
  <link name="wheel"/>
  <link name="spinner"/>
  <joint name="wheel_joint" type="continuous">
    <parent link="base"/><child link="wheel"/>
    <origin xyz="0 0.2 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="spinner_joint" type="continuous">
    <parent link="wheel"/><child link="spinner"/>
    <origin xyz="0.1 0 0.05"/>
    <axis xyz="1 0 0"/>
    <limit effort="5" velocity="10"/>
  </joint>
</robot>
