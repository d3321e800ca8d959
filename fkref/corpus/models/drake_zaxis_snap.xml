<!-- Exercises: MJCF, for Drake: a body oriented by zaxis="1e-8 0 1", 1e-8 rad from +z. MuJoCo's
     compiler (mjuu_z2quat, whose mjuu_normvec returns 0 for a vector of squared norm
     below 1e-14) snaps any zaxis within about 1e-7 rad of +z to the identity, and fkref
     follows it; Drake's parser (Quaternion::FromTwoVectors) keeps the exact minimal
     rotation, so "nearly_up" is turned 1e-8 rad about y. -->
<mujoco model="drake_zaxis_snap">
  <compiler angle="radian"/>
  <worldbody>
    <body name="nearly_up" pos="0 0 1" zaxis="1e-8 0 1">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="hinge" axis="1 0 0"/>
    </body>
  </worldbody>
</mujoco>
