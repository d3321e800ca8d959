<!-- Exercises: MuJoCo's XML writer rounds to 6 significant digits: a thin plate's principal inertias
     (A + B = C, which MuJoCo's compiler accepts) saved by mj_saveLastXML as 0.0105193,
     0.00853439, 0.0019849 break A + B >= C, so MuJoCo rejects the MJCF it wrote itself.
     The URDF loads; its MuJoCo conversion (robots.mjcf_conversion) does not load back. -->
<robot name="plate">
  <link name="base"/>
  <link name="plate">
    <inertial><origin xyz="0 0 0"/><mass value="1"/>
      <inertia ixx="0.0019849012345" iyy="0.0085343912345" izz="0.010519292469" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="hinge" type="revolute"><parent link="base"/><child link="plate"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
