<!-- quadrotor_base: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 hector_description/quadrotor_base.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="hector">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_link">
      <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="1.477" diaginertia="0.0218 0.01152 0.01152"/>
    </body>
  </worldbody>
</mujoco>
