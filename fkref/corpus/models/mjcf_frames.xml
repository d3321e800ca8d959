<!-- Exercises: MJCF: <frame>: nested and rotated frames moving the bodies, joints (pos and axis)
     and inertials in them, frames in the world body and inside a body, a childclass on
     a frame, and a body after a frame keeping its own pose. -->
<mujoco model="mjcf_frames">
  <compiler angle="radian"/>
  <default>
    <default class="tilted">
      <joint axis="1 1 0" pos="0.1 0 0"/>
    </default>
  </default>
  <worldbody>
    <frame pos="1 0 0" euler="0 0 1.5707963267948966">
      <frame pos="0 1 0" euler="0.5 0 0">
        <body name="a" pos="0.2 0 0">
          <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
          <joint name="ja" axis="0 0 1"/>
          <frame pos="0 0.3 0" euler="0 0.7 0" childclass="tilted">
            <joint name="ja_in_frame"/>
            <inertial pos="0 0 0.2" mass="2" diaginertia="0.01 0.01 0.01"/>
            <body name="b" pos="0 0 0.4">
              <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
              <joint name="jb" type="slide"/>
            </body>
          </frame>
          <body name="c" pos="0 0 -0.2" euler="0.1 0 0">
            <inertial pos="0.1 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
            <joint name="jc" axis="0 1 0" pos="0 0 0.1"/>
          </body>
        </body>
      </frame>
    </frame>
  </worldbody>
</mujoco>
