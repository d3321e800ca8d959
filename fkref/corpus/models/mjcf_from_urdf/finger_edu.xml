<!-- finger_edu: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 finger_edu_description/finger_edu.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="fingeredu">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_link">
      <inertial pos="0 0 0" mass="1" diaginertia="4.16667e-06 4.16667e-06 4.16667e-06"/>
      <body name="finger_base_link" pos="0 0 0.283">
        <inertial pos="-0.1 0 0.4" mass="1" diaginertia="0.0608333 0.0566667 0.0108333"/>
        <body name="finger_upper_link">
          <inertial pos="-0.079 0 0" quat="0.531109 0.531109 0.466822 0.466822" mass="0.14854" diaginertia="0.000416469 0.00041 2.35312e-05"/>
          <joint name="finger_base_to_upper_joint" range="-1.5708 1.5708" actuatorfrcrange="-1000 1000" axis="-1 0 0"/>
          <body name="finger_middle_link" pos="0 -0.014 0">
            <inertial pos="0 -0.019 -0.079" quat="0.705644 0.0454575 -0.0454575 0.705644" mass="0.14854" diaginertia="0.000416469 0.00041 2.35312e-05"/>
            <joint name="finger_upper_to_middle_joint" range="-1.5708 1.5708" actuatorfrcrange="-1000 1000" axis="0 1 0"/>
            <body name="finger_lower_link" pos="0 -0.03745 -0.16">
              <inertial pos="0 -0.009 -0.089" mass="0.0307" diaginertia="0.00012 0.00012 1e-12"/>
              <joint name="finger_middle_to_lower_joint" range="-3.14159 3.14159" actuatorfrcrange="-1000 1000" axis="0 1 0"/>
              <body name="finger_tip_link" pos="0 -0.008 -0.16">
                <inertial pos="0 0 0" mass="0.01" diaginertia="1.66667e-07 1.66667e-07 1.66667e-07"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
