<!-- double_pendulum_simple: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 double_pendulum_description/double_pendulum_simple.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="2dof_planar">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_link">
      <inertial pos="0 0 0" mass="0.1" diaginertia="1 1 1"/>
      <body name="link1" pos="0.025 0 0">
        <inertial pos="0 0 0.05" mass="0.2" diaginertia="0.000177083 0.000177083 2.0833e-05"/>
        <joint name="joint1" damping="0.05" axis="1 0 0" limited="false"/>
        <body name="link2" pos="0.0125 0 0.1">
          <inertial pos="0 0 0.1" quat="0.5 0.5 -0.5 0.5" mass="0.3" diaginertia="0.002 0.00101563 0.00101563"/>
          <joint name="joint2" damping="0.05" axis="1 0 0" limited="false"/>
          <body name="link3" pos="0 0 0.2">
            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
