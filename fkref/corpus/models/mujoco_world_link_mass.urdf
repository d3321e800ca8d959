<?xml version="1.0"?>
<!-- Exercises: a root link named "world" that has an <inertial> (2 kg at x = 1 m), and a
     revolute arm below it (1 kg at 0.5 m along the arm). In URDF "world" is a link like
     any other, so the centre of mass counts its 2 kg at x = 1 m. MuJoCo's URDF importer
     merges the link into its world body, inertial included: its mass is counted
     (body_subtreemass[0]) but placed at the origin (mj_kinematics sets the world body's
     xipos to 0), so subtree_com[0] is 2/3 m short in x; its Jacobian is right. -->
<robot name="mujoco_world_link_mass">
  <link name="world">
    <inertial>
      <origin xyz="1 0 0"/>
      <mass value="2"/>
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
  <joint name="shoulder" type="revolute">
    <parent link="world"/><child link="arm"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
</robot>
