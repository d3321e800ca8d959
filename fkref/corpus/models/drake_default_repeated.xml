<!-- Exercises: MJCF, for Drake: two top-level <default> elements. MuJoCo merges them into the
     class "main": the joint takes axis="0 1 0" from the first and ref="0.5" from the
     second. Drake's parser (ParseClassDefaults: defaults_[key] = element) keeps only the
     last <joint> default of a class: "hinge" takes the ref but MuJoCo's default axis z. -->
<mujoco model="drake_default_repeated">
  <compiler angle="radian"/>
  <default>
    <joint axis="0 1 0"/>
  </default>
  <default>
    <joint ref="0.5"/>
  </default>
  <worldbody>
    <body name="arm">
      <inertial pos="0.5 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="hinge"/>
      <body name="tip" pos="1 0 0"/>
    </body>
  </worldbody>
</mujoco>
