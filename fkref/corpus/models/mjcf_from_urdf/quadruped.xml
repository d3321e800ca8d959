<!-- quadruped: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 quadruped_description/quadruped.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="quadroped">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_link">
      <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="2" diaginertia="0.0333333 0.0270833 0.00708333"/>
      <body name="FL_upperleg" pos="-0.1 0.2 0">
        <inertial pos="0 0 -0.0793" mass="0.162" diaginertia="0.000469609 0.000469609 1e-06"/>
        <joint name="FL_HFE" range="-10 10" actuatorfrcrange="-1000 1000" axis="1 0 0"/>
        <body name="FL_shank" pos="0 0 -0.16">
          <inertial pos="0 0 -0.0756" mass="0.021" diaginertia="8.7575e-05 8.7575e-05 1e-06"/>
          <joint name="FL_KFE" actuatorfrcrange="-1000 1000" axis="1 0 0" limited="false"/>
          <body name="FL_contact" pos="0 0 -0.16">
            <inertial pos="0 0 0" mass="0.01" diaginertia="0 0 0"/>
          </body>
        </body>
      </body>
      <body name="FR_upperleg" pos="0.1 0.2 0">
        <inertial pos="0 0 -0.0793" mass="0.162" diaginertia="0.000469609 0.000469609 1e-06"/>
        <joint name="FR_HFE" range="-10 10" actuatorfrcrange="-1000 1000" axis="1 0 0"/>
        <body name="FR_shank" pos="0 0 -0.16">
          <inertial pos="0 0 -0.0756" mass="0.021" diaginertia="8.7575e-05 8.7575e-05 1e-06"/>
          <joint name="FR_KFE" actuatorfrcrange="-1000 1000" axis="1 0 0" limited="false"/>
          <body name="FR_contact" pos="0 0 -0.16">
            <inertial pos="0 0 0" mass="0.01" diaginertia="0 0 0"/>
          </body>
        </body>
      </body>
      <body name="BL_upperleg" pos="-0.1 -0.2 0">
        <inertial pos="0 0 -0.0793" mass="0.162" diaginertia="0.000469609 0.000469609 1e-06"/>
        <joint name="BL_HFE" range="-10 10" actuatorfrcrange="-1000 1000" axis="1 0 0"/>
        <body name="BL_shank" pos="0 0 -0.16">
          <inertial pos="0 0 -0.0756" mass="0.021" diaginertia="8.7575e-05 8.7575e-05 1e-06"/>
          <joint name="BL_KFE" actuatorfrcrange="-1000 1000" axis="1 0 0" limited="false"/>
          <body name="BL_contact" pos="0 0 -0.16">
            <inertial pos="0 0 0" mass="0.01" diaginertia="0 0 0"/>
          </body>
        </body>
      </body>
      <body name="BR_upperleg" pos="0.1 -0.2 0">
        <inertial pos="0 0 -0.0793" mass="0.162" diaginertia="0.000469609 0.000469609 1e-06"/>
        <joint name="BR_HFE" range="-10 10" actuatorfrcrange="-1000 1000" axis="1 0 0"/>
        <body name="BR_shank" pos="0 0 -0.16">
          <inertial pos="0 0 -0.0756" mass="0.021" diaginertia="8.7575e-05 8.7575e-05 1e-06"/>
          <joint name="BR_KFE" actuatorfrcrange="-1000 1000" axis="1 0 0" limited="false"/>
          <body name="BR_contact" pos="0 0 -0.16">
            <inertial pos="0 0 0" mass="0.01" diaginertia="0 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
