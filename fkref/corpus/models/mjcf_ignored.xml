<!-- Exercises: MJCF: what kinematics ignores: geometry, sites, cameras, lights, assets, options,
     visual, size, statistic, contacts, tendons, actuators, sensors, keyframes (qpos0 is
     not the keyframe's), equality constraints (the tree's FK, the weld ignored), and a
     mocap body (fixed at its pose); geoms give a body its mass in MuJoCo (fkref: unknown,
     a warning). -->
<mujoco model="mjcf_ignored">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>
  <size memory="1M"/>
  <visual><global offwidth="800"/></visual>
  <statistic extent="2"/>
  <asset><texture name="grid" type="2d" builtin="checker" width="8" height="8"/><material name="m" texture="grid"/></asset>
  <worldbody>
    <light pos="0 0 3"/>
    <geom name="floor" type="plane" size="5 5 0.1"/>
    <camera name="cam" pos="0 -2 1" xyaxes="1 0 0 0 1 2"/>
    <body name="link1" pos="0 0 0.5">
      <joint name="j1" axis="0 1 0" range="-1 1"/>
      <geom name="g1" type="capsule" fromto="0 0 0 0.3 0 0" size="0.03" material="m"/>
      <site name="s1" pos="0.3 0 0"/>
      <camera name="c1" pos="0 0 1"/>
      <body name="link2" pos="0.3 0 0">
        <joint name="j2" axis="0 1 0"/>
        <geom type="box" size="0.1 0.02 0.02" pos="0.1 0 0"/>
        <site name="s2" pos="0.2 0 0"/>
      </body>
    </body>
    <body name="target" mocap="true" pos="0.5 0 0.5" euler="0 0.3 0"/>
  </worldbody>
  <contact><exclude body1="link1" body2="link2"/></contact>
  <tendon><fixed name="t"><joint joint="j1" coef="1"/><joint joint="j2" coef="-1"/></fixed></tendon>
  <equality><weld body1="link2" body2="target"/><joint joint1="j1" joint2="j2"/></equality>
  <actuator><motor joint="j1" gear="10"/><position joint="j2" kp="5"/></actuator>
  <sensor><jointpos joint="j1"/><framepos objtype="site" objname="s2"/></sensor>
  <keyframe><key name="k" qpos="0.5 -0.3"/></keyframe>
</mujoco>
