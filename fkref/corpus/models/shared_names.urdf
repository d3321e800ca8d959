<?xml version="1.0"?>
<!-- Exercises: links and joints sharing names (URDF keeps them in separate namespaces),
     so nothing may look a joint up by a link's name or the other way round. -->
<robot name="shared_names">
  <link name="base"/>
  <link name="shoulder"/>
  <link name="elbow"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="shoulder"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
  <joint name="base" type="revolute">
    <parent link="shoulder"/><child link="elbow"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="1"/>
  </joint>
</robot>
