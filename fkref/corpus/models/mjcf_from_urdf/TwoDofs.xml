<!-- TwoDofs: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 asr_twodof_description/TwoDofs.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="twodofs">
  <compiler angle="radian"/>

  <worldbody>
    <body name="ground" quat="0.707388 0 0 -0.706825">
      <inertial pos="0 0 0" mass="1" diaginertia="0.1 0.1 0.1"/>
      <body name="Link1" pos="0 0.044 0.18">
        <inertial pos="0 0.085 0" mass="0.55" diaginertia="0.001 0.001 0.001"/>
        <joint name="J1" range="-3.14 3.14" actuatorfrcrange="-30 30"/>
        <body name="Link2" pos="0 0.089 0">
          <inertial pos="0 0.085 0" mass="0.55" diaginertia="0.001 0.001 0.001"/>
          <joint name="J2" range="-3.14 3.14" actuatorfrcrange="-30 30"/>
          <body name="Tip" pos="0 0.122 0">
            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
