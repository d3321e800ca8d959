<!-- borinot_flying_arm_2: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 borinot_description/borinot_flying_arm_2.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="borinot_flynig_arm_2">
  <compiler angle="radian"/>

  <worldbody>
    <body name="borinot__base_link">
      <inertial pos="0 0.00244 0.0202" quat="0.5 0.5 -0.5 0.5" mass="2.647" diaginertia="0.0398072 0.0272464 0.0268547"/>
      <body name="flying_arm_2__link1" pos="0.064701 -0.022177 -0.05075" quat="-2.59734e-06 -2.59735e-06 -0.707108 -0.707105">
        <inertial pos="1.377e-05 -0.078707 -0.0193585" quat="0.469114 0.529086 -0.529086 0.469114" mass="0.148538" diaginertia="0.000417563 0.00041107 2.46069e-05"/>
        <joint name="flying_arm_2__j_bl_link1" range="-1.6708 1.6708" actuatorfrcrange="-2.5 2.5" axis="0 0 -1"/>
        <body name="flying_arm_2__link2" pos="0 -0.16 -0.03715">
          <inertial pos="0 -0.1149 -0.021" quat="0.5 0.5 -0.5 0.5" mass="0.115" diaginertia="0.00017938 0.00017554 1.972e-05"/>
          <joint name="flying_arm_2__j_link1_link2" range="-1.6708 1.6708" actuatorfrcrange="-2.5 2.5" axis="0 0 -1"/>
          <body name="flying_arm_2__ee" pos="0 -0.13 0" quat="0.707105 0 0 -0.707108">
            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
