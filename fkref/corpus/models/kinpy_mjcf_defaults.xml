<!-- Exercises: MJCF: joint axes from <default> classes (the implicit main class, a class named on the joint, a
     body's childclass), the joints' types written on them. A reader that does not apply defaults moves every
     joint along its own default axis, 0 0 1. -->
<mujoco model="kinpy_mjcf_defaults">
  <compiler angle="radian"/>
  <default>
    <joint axis="1 0 0"/>
    <default class="tilted">
      <joint axis="0 1 0"/>
    </default>
  </default>
  <worldbody>
    <body name="base" pos="0 0 0.2">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="main_axis" type="hinge"/>
      <body name="upper" pos="0.3 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="class_axis" type="hinge" class="tilted"/>
        <body name="lower" pos="0.3 0 0" childclass="tilted">
          <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
          <joint name="childclass_slide" type="slide"/>
          <body name="tip" pos="0.1 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
