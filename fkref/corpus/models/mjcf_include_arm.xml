<!-- Exercises: MJCF: included by mjcf_include.xml (and a model of its own): a default class and a
     world body section. Included, the includer's <compiler angle="radian"> applies. -->
<mujoco model="mjcf_include_arm">
  <default>
    <default class="arm_joint">
      <joint axis="0 1 0" range="-1 1"/>
    </default>
  </default>
  <worldbody>
    <body name="arm" pos="0 0 0.5" euler="0 0.5 0">
      <inertial pos="0 0 0.1" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="arm_joint" class="arm_joint"/>
      <body name="forearm" pos="0 0 0.3">
        <inertial pos="0 0 0.1" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="forearm_joint" class="arm_joint"/>
      </body>
    </body>
  </worldbody>
</mujoco>
