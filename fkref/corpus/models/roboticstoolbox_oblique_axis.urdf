<!-- Exercises: unit axes with two or more non-zero components (not along x, y or z),
     on a revolute, a prismatic and a fixed joint (an <axis> on a fixed joint means
     nothing: its child must not move). -->
<robot name="roboticstoolbox_oblique_axis">
  <link name="base"/>
  <link name="hinge"/>
  <link name="slider"/>
  <link name="bracket"/>
  <joint name="oblique_revolute" type="revolute">
    <parent link="base"/><child link="hinge"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <joint name="oblique_prismatic" type="prismatic">
    <parent link="base"/><child link="slider"/>
    <origin xyz="0.1 0 0"/>
    <axis xyz="0.8 0 0.6"/>
    <limit lower="-0.5" upper="0.5" effort="10" velocity="1"/>
  </joint>
  <joint name="oblique_fixed" type="fixed">
    <parent link="base"/><child link="bracket"/>
    <origin xyz="0 0.1 0"/>
    <axis xyz="0.6 0.8 0"/>
  </joint>
</robot>
