<!-- double_pendulum: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 double_pendulum_description/double_pendulum.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="2dof_planar">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_link">
      <inertial pos="0.0030299 2.6279e-13 0.02912" quat="0.675622 0.723812 0.0956568 -0.102373" mass="0.10159" diaginertia="2.70483e-05 1.8107e-05 1.80417e-05"/>
      <body name="link1" pos="0.0060872 0 0.035">
        <inertial pos="0.0086107 2.1727e-06 0.036012" quat="0.999685 4.83195e-05 -0.0251083 7.27127e-05" mass="0.26703" diaginertia="0.000409212 0.00038791 3.54791e-05"/>
        <joint name="joint1" damping="0.05" axis="1 0 0" limited="false"/>
        <body name="link2" pos="0.023 0 0.1">
          <inertial pos="-0.0050107 1.9371e-10 0.10088" quat="1 -2.27298e-09 1.26229e-05 -2.21418e-08" mass="0.33238" diaginertia="0.0011753 0.0011666 1.4553e-05"/>
          <joint name="joint2" damping="0.05" axis="1 0 0" limited="false"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
