<!-- iris: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 iris_description/iris.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="iris">
  <compiler angle="radian"/>

  <worldbody>
    <body name="iris__base_link">
      <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="1.5" diaginertia="0.055225 0.029125 0.029125"/>
      <body name="iris__/imu_link">
        <inertial pos="0 0 0" mass="0.015" diaginertia="1e-05 1e-05 1e-05"/>
      </body>
      <body name="iris__rotor_0" pos="0.13 -0.22 0.023">
        <inertial pos="0 0 0" quat="0 0.707107 0 0.707107" mass="0.005" diaginertia="0.000274004 0.000273104 9.75e-07"/>
        <joint name="iris__rotor_0_joint" range="-1e+16 1e+16"/>
      </body>
      <body name="iris__rotor_1" pos="-0.13 0.2 0.023">
        <inertial pos="0 0 0" quat="0 0.707107 0 0.707107" mass="0.005" diaginertia="0.000274004 0.000273104 9.75e-07"/>
        <joint name="iris__rotor_1_joint" range="-1e+16 1e+16"/>
      </body>
      <body name="iris__rotor_2" pos="0.13 0.22 0.023">
        <inertial pos="0 0 0" quat="0 0.707107 0 0.707107" mass="0.005" diaginertia="0.000274004 0.000273104 9.75e-07"/>
        <joint name="iris__rotor_2_joint" range="-1e+16 1e+16"/>
      </body>
      <body name="iris__rotor_3" pos="-0.13 -0.2 0.023">
        <inertial pos="0 0 0" quat="0 0.707107 0 0.707107" mass="0.005" diaginertia="0.000274004 0.000273104 9.75e-07"/>
        <joint name="iris__rotor_3_joint" range="-1e+16 1e+16"/>
      </body>
    </body>
  </worldbody>
</mujoco>
