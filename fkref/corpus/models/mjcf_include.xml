<!-- Exercises: MJCF: <include file> at the top level: the included file's elements (a default
     class, a world body section) take the place of the include; the compiler here
     applies to them; a second <worldbody> section, using the included class. -->
<mujoco model="mjcf_include">
  <compiler angle="radian"/>
  <include file="mjcf_include_arm.xml"/>
  <worldbody>
    <body name="other" pos="1 0 0">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="other_joint" class="arm_joint"/>
    </body>
  </worldbody>
</mujoco>
