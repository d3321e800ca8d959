<!-- so100: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 so_arm_description/so100.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="so_arm100">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <body name="shoulder" pos="0 -0.0452 0.0165" quat="0.707109 0.707105 0 0">
        <inertial pos="-9.07886e-05 0.0590972 0.031089" mass="0.119226" diaginertia="5.94278e-05 5.89975e-05 3.13712e-05"/>
        <joint name="shoulder_pan" range="-2 2" actuatorfrcrange="-35 35" axis="0 1 0"/>
        <body name="upper_arm" pos="0 0.1025 0.0306" quat="0.62161 -0.783327 0 0">
          <inertial pos="-1.72052e-05 0.0701802 0.00310545" mass="0.162409" diaginertia="0.000213312 0.000167164 7.01522e-05"/>
          <joint name="shoulder_lift" range="0 3.5" actuatorfrcrange="-35 35" axis="1 0 0"/>
          <body name="lower_arm" pos="0 0.11257 0.028" quat="0.707109 0.707105 0 0">
            <inertial pos="-0.00339604 0.00137796 0.0768007" mass="0.147968" diaginertia="0.000138803 0.000107748 4.84242e-05"/>
            <joint name="elbow_flex" range="-3.14158 0" actuatorfrcrange="-35 35" axis="1 0 0"/>
            <body name="wrist" pos="0 0.0052 0.1349" quat="0.877583 -0.479426 0 0">
              <inertial pos="-0.00852653 -0.0352279 -2.34622e-05" mass="0.0661321" diaginertia="3.45403e-05 2.39041e-05 1.94704e-05"/>
              <joint name="wrist_flex" range="-2.5 1.2" actuatorfrcrange="-35 35" axis="1 0 0"/>
              <body name="gripper" pos="0 -0.0601 0" quat="0.707109 0 0.707105 0">
                <inertial pos="0.00552377 -0.0280167 0.000483583" mass="0.0929859" diaginertia="5.03136e-05 4.64098e-05 2.72961e-05"/>
                <joint name="wrist_roll" range="-3.14158 3.14158" actuatorfrcrange="-35 35" axis="0 1 0"/>
                <body name="jaw" pos="-0.0202 -0.0244 0" quat="6.32679e-06 0 1 0">
                  <inertial pos="-0.00161745 -0.0303473 0.000449646" mass="0.0202444" diaginertia="1.11265e-05 8.99651e-06 2.99548e-06"/>
                  <joint name="gripper" range="-0.2 2" actuatorfrcrange="-35 35"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
