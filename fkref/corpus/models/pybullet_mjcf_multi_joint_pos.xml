<!-- Exercises: PyBullet (MJCF): two hinges in one body at different pos. MuJoCo applies each joint
     at its pos in the body frame as the joints before it moved it; PyBullet's MJCF
     importer (parseBody) places every joint after the first, and the body, by undoing
     the first joint's pos instead of the previous one's: 'a' (and 'b' below it) is off
     by the difference of the two pos, even at qpos 0. 'c', whose two joints share one
     pos, agrees. Every number is exact in float32. -->
<mujoco model="pybullet_mjcf_multi_joint_pos">
  <compiler angle="radian"/>
  <worldbody>
    <body name="base" pos="0 0 0.5">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="root" type="hinge" axis="0 0 1"/>
      <body name="a" pos="0.5 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="a1" type="hinge" axis="0 0 1" pos="0.25 0 0"/>
        <joint name="a2" type="hinge" axis="0 1 0" pos="0 0 0.5"/>
        <body name="b" pos="0.5 0 0">
          <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
          <joint name="b1" type="hinge" axis="1 0 0"/>
        </body>
      </body>
      <body name="c" pos="0 0.5 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="c1" type="hinge" axis="0 0 1" pos="0.25 0 0"/>
        <joint name="c2" type="slide" axis="0 1 0" pos="0.25 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
