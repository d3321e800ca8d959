<?xml version="1.0"?>
<!-- Exercises: an <origin> written directly under <link> (as so101's gripper_frame_link
     has, there the identity). URDF has no link origin: the element is ignored, the link
     frame is its joint's frame. A parser that reads it moves that link, not its child. -->
<robot name="kinpy_link_origin">
  <link name="base"/>
  <link name="offset_link">
    <origin xyz="0.5 0 0" rpy="0 0 1.0"/>
  </link>
  <link name="tip"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="offset_link"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <joint name="j2" type="fixed">
    <parent link="offset_link"/><child link="tip"/>
    <origin xyz="0.2 0 0"/>
  </joint>
</robot>
