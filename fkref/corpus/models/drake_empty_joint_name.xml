<!-- Exercises: MJCF, for Drake: a joint with name="". MuJoCo reads an empty name as no name (the
     joint is joint#0 in fkref). Drake's MJCF parser takes "" as the name, and the plant
     fails an internal assertion on it (LinkJointGraph::Joint: "condition '!name_.empty()'
     failed"), which would abort a C++ program and which pydrake raises as SystemExit:
     the model does not load. -->
<mujoco model="drake_empty_joint_name">
  <compiler angle="radian"/>
  <worldbody>
    <body name="arm">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="" axis="0 0 1"/>
    </body>
  </worldbody>
</mujoco>
