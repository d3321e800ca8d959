<!-- Exercises: MJCF: several joints in one body, applied in order, each at its pos in the body
     frame as the joints before it moved it: hinge, slide, hinge at offset anchors with
     oblique axes and refs, then a ball; and a body whose last joint is at the origin
     (no fixed joint after it). -->
<mujoco model="mjcf_multi_joint">
  <compiler angle="radian"/>
  <worldbody>
    <body name="a" pos="0.1 0.2 0.3" euler="0.2 0.1 0">
      <inertial pos="0.1 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="h1" axis="0 0 1" pos="0.2 0 0"/>
      <joint name="s1" type="slide" axis="1 0 1" ref="0.1"/>
      <joint name="h2" axis="1 1 0" pos="0 0.3 0.1" ref="0.4" range="-1 1"/>
      <joint name="b1" type="ball" pos="0 0 0.2"/>
      <body name="b" pos="0 0 0.5">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="bh1" axis="0 1 0" pos="0.1 0 0"/>
        <joint name="bh2" axis="1 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
