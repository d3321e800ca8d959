<?xml version="1.0"?>
<!-- Exercises: origins at gimbal lock (pitch = +pi/2 and -pi/2, where roll and yaw
     share an axis), and half turns, where rpy conversions commonly go wrong. -->
<robot name="gimbal_lock">
  <link name="base"/>
  <link name="l1"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="l4"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0.1 0 0" rpy="0.3 1.5707963267948966 0.4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0 0.1 0" rpy="-0.5 -1.5707963267948966 0.9"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <joint name="j3" type="fixed">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0 0 0.1" rpy="3.141592653589793 0 3.141592653589793"/>
  </joint>
  <joint name="j4" type="continuous">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0.1 0.1 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
