<!-- Exercises: PyBullet (MJCF): joints with ref and pos. PyBullet's MJCF importer never reads ref:
     its coordinate is 0 where the file poses the body, MuJoCo's qpos is ref there. The
     adapter sets each joint to qpos - ref (adaptation mjcf_ref_offset); a single joint's
     pos is read right: it agrees. Every number is exact in float32. -->
<mujoco model="pybullet_mjcf_ref">
  <compiler angle="radian"/>
  <worldbody>
    <body name="a" pos="0 0 0.5" quat="0.5 0.5 0.5 0.5">
      <inertial pos="0.125 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="hinge_ref" type="hinge" axis="0 0 1" ref="0.5" range="-1 2"/>
      <body name="b" pos="0.5 0 0">
        <inertial pos="0 0 0.125" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="hinge_pos_ref" type="hinge" axis="0 1 0" pos="0.25 0.125 0" ref="-1"/>
        <body name="c" pos="0 0 0.5">
          <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
          <joint name="slide_ref" type="slide" axis="1 0 0" pos="0.5 0.5 0.5" ref="0.25"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
