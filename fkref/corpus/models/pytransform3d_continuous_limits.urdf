<?xml version="1.0"?>
<!-- Exercises: a continuous joint with a <limit lower upper> written (as kinova's and
     double_pendulum_continuous's are). A continuous joint has no limits (URDF ignores
     lower and upper there): its value must not be clipped to them. -->
<robot name="pytransform3d_continuous_limits">
  <link name="base"/>
  <link name="wheel"/>
  <joint name="spin" type="continuous">
    <parent link="base"/><child link="wheel"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" effort="10" velocity="1"/>
  </joint>
</robot>
