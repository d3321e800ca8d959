<!-- Exercises: MJCF: <default> classes: the implicit "main", nested classes inheriting and
     overriding joint type, axis, pos, range, ref and limited, class on joints,
     childclass on bodies and frames (inherited by nested bodies), a class named on an
     element overriding the childclass, and a second top-level <default> adding to main. -->
<mujoco model="mjcf_defaults">
  <default>
    <joint axis="0 1 0" range="-45 45"/>
    <geom size="0.05"/>
    <default class="arm">
      <joint pos="0 0 0.1" ref="10"/>
      <default class="wrist">
        <joint axis="1 0 0" limited="false"/>
      </default>
    </default>
    <default class="rail">
      <joint type="slide" axis="0 0 1" range="0 0.5" ref="0.25"/>
    </default>
  </default>
  <default>
    <joint ref="5"/>
  </default>
  <worldbody>
    <body name="base">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <joint name="main_joint"/>
      <body name="upper" pos="0 0 0.3" childclass="arm">
        <inertial pos="0 0 0.1" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="shoulder"/>
        <joint name="shoulder_roll" class="wrist" ref="0"/>
        <body name="lower" pos="0 0 0.3">
          <inertial pos="0 0 0.1" mass="1" diaginertia="0.01 0.01 0.01"/>
          <joint name="elbow" axis="0 0 1"/>
          <frame childclass="wrist" pos="0 0 0.2">
            <body name="hand">
              <inertial pos="0 0 0" mass="0.3" diaginertia="0.001 0.001 0.001"/>
              <joint name="wrist_joint"/>
              <joint name="hand_rail" class="rail"/>
            </body>
          </frame>
        </body>
      </body>
      <body name="carriage" pos="0.5 0 0" childclass="rail">
        <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
        <joint name="carriage_slide"/>
        <joint name="carriage_hinge" type="hinge" class="main"/>
      </body>
    </body>
  </worldbody>
</mujoco>
