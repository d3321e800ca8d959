<!-- Exercises: MJCF, for Drake: <compiler boundmass="1">, MuJoCo's lower bound on every body's mass:
     "light" (mass 0.1) weighs 1 kg in MuJoCo and in fkref. Drake's parser ignores
     boundmass (it warns the attribute is unsupported): "light" weighs 0.1 kg there, so
     the centre of mass is off (link poses and Jacobians agree). -->
<mujoco model="drake_boundmass">
  <compiler angle="radian" boundmass="1"/>
  <worldbody>
    <body name="arm">
      <inertial pos="0 0 0" mass="2" diaginertia="0.01 0.01 0.01"/>
      <joint name="hinge" axis="0 0 1"/>
      <body name="light" pos="1 0 0">
        <inertial pos="0 0 0" mass="0.1" diaginertia="0.01 0.01 0.01"/>
      </body>
    </body>
  </worldbody>
</mujoco>
