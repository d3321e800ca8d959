<!-- Exercises: MJCF: <compiler eulerseq="XYZ">, extrinsic (upper case: about the fixed axes), on bodies,
     a frame and an euler at gimbal lock (the middle angle 90 degrees). -->
<mujoco model="mjcf_eulerseq_extrinsic">
  <compiler eulerseq="XYZ"/>
  <worldbody>
    <body name="a" pos="0.1 0.2 0.3" euler="10 20 30">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="ja" axis="1 0 0"/>
      <frame euler="-40 25 70">
        <body name="b" pos="0.3 0 0" euler="30 90 -60">
          <inertial pos="0 0.1 0" mass="1" diaginertia="0.01 0.01 0.01"/>
          <joint name="jb" axis="0 1 0"/>
          <body name="c" pos="0 0 0.2" euler="170 -89.999 5"/>
        </body>
      </frame>
    </body>
  </worldbody>
</mujoco>
