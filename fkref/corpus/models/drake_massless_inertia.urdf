<?xml version="1.0"?>
<!-- Exercises: a link whose <inertial> has mass 0 but a non-zero <inertia> (as bolt's feet):
     it weighs 0 kg, so the centre of mass is the base's and the arm's, 0.25 m along the
     arm. Drake's parser finds the inertia non-physical and substitutes a 1 kg sphere
     (with a warning), which moves its centre of mass to 0.5 m along the arm. -->
<robot name="drake_massless_inertia">
  <link name="base">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="arm">
    <inertial>
      <origin xyz="0.5 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="tip">
    <inertial>
      <mass value="0"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="arm"/><child link="tip"/>
    <origin xyz="1 0 0"/>
  </joint>
</robot>
