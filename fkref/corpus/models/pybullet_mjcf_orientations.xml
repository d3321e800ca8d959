<!-- Exercises: PyBullet (MJCF): a body's orientation forms. PyBullet's MJCF importer reads a body's
     pos and quat only (parseTransform): 'euler', 'axisangle', 'xyaxes' and 'zaxis' are
     ignored (those bodies keep the parent's axes), so <compiler angle> and eulerseq
     change no pose; 'quat' agrees. Every number is exact in float32. -->
<mujoco model="pybullet_mjcf_orientations">
  <compiler angle="radian"/>
  <worldbody>
    <body name="base" pos="0 0 0.5">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="j" type="hinge" axis="1 0 0"/>
      <body name="quat" pos="0.5 0 0" quat="0.5 0.5 0.5 0.5">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      </body>
      <body name="euler" pos="0 0.5 0" euler="0 0 1.5">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      </body>
      <body name="axisangle" pos="0 0 0.5" axisangle="0 1 0 1">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      </body>
      <body name="xyaxes" pos="0.5 0.5 0" xyaxes="0 1 0 -1 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      </body>
      <body name="zaxis" pos="0 0.5 0.5" zaxis="1 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      </body>
    </body>
  </worldbody>
</mujoco>
