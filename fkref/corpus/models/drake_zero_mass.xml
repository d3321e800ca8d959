<!-- Exercises: MJCF, for Drake: an <inertial> of mass 0 (a frame-like body; MuJoCo compiles it, and
     its URDF importer writes such bodies). Drake's MJCF parser (ParseInertial,
     SpatialInertia::MakeFromCentralInertia) fails an internal assertion on it, "condition
     'mass > 0' failed" in UnitInertia::SetFromRotationalInertia, which would abort a C++
     program and which pydrake raises as SystemExit: the model does not load. -->
<mujoco model="drake_zero_mass">
  <compiler angle="radian"/>
  <worldbody>
    <body name="arm">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="hinge" axis="0 0 1"/>
      <body name="tool" pos="1 0 0">
        <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
