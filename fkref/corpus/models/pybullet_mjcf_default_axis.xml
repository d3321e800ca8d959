<!-- Exercises: PyBullet (MJCF): joint attributes from <default> classes. PyBullet's MJCF importer
     reads only <default><joint limited> (parseDefaults): a class's axis and pos, given
     here through 'class' and 'childclass', never reach its joints, which turn about x
     (its axis default) at the body origin. The types are written on the joints. -->
<mujoco model="pybullet_mjcf_default_axis">
  <compiler angle="radian"/>
  <default>
    <joint axis="0 1 0"/>
    <default class="offset">
      <joint axis="0 0 1" pos="0.25 0 0"/>
    </default>
  </default>
  <worldbody>
    <body name="a" pos="0 0 0.5">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="main_axis" type="hinge"/>
      <body name="b" pos="0.5 0 0">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="class_axis" type="hinge" class="offset"/>
        <body name="c" pos="0.5 0 0" childclass="offset">
          <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
          <joint name="childclass_axis" type="hinge"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
