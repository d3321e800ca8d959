<!-- simple_humanoid: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 simple_humanoid_description/simple_humanoid.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="simple_humanoid">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_link">
      <body name="BODY">
        <inertial pos="0 0 0.0375" mass="27" diaginertia="1 1 1"/>
        <body name="RLEG_LINK1" pos="0 -0.09 0">
          <inertial pos="0 -0.1 0" mass="2.5" diaginertia="1 1 1"/>
          <joint name="RLEG_HIP_R" range="-0.349066 1.5708" actuatorfrcrange="-100 100" axis="1 0 0"/>
          <body name="RLEG_LINK2">
            <inertial pos="0 0 -0.15" mass="2" diaginertia="1 1 1"/>
            <joint name="RLEG_HIP_P" range="-0.5236 0.5236" actuatorfrcrange="-160 160" axis="0 1 0"/>
            <body name="RLEG_LINK3" pos="0 0 -0.3535">
              <inertial pos="0 -0.04 0" mass="5.1" diaginertia="1 1 1"/>
              <joint name="RLEG_HIP_Y" range="-2.095 0.7" actuatorfrcrange="-160 160"/>
              <body name="RLEG_LINK4">
                <inertial pos="0 0 -0.3" mass="7" diaginertia="1 1 1"/>
                <joint name="RLEG_KNEE" range="0 2.618" actuatorfrcrange="-300 300" axis="0 1 0"/>
                <body name="RLEG_LINK5" pos="0 0 -0.3">
                  <inertial pos="-0.15 0 0" mass="2.5" diaginertia="1 1 1"/>
                  <joint name="RLEG_ANKLE_P" range="0 2.618" actuatorfrcrange="-30 30" axis="0 1 0"/>
                  <body name="r_ankle">
                    <inertial pos="0.28 0 -0.2" mass="1.9" diaginertia="1 1 1"/>
                    <joint name="RLEG_ANKLE_R" range="-1.27 0.68" actuatorfrcrange="-160 160" axis="1 0 0"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="LLEG_LINK1" pos="0 0.09 0">
          <inertial pos="0 0.1 0" mass="2.5" diaginertia="1 1 1"/>
          <joint name="LLEG_HIP_R" range="-0.349066 1.5708" actuatorfrcrange="-100 100" axis="1 0 0"/>
          <body name="LLEG_LINK2">
            <inertial pos="0 0 -0.15" mass="2" diaginertia="1 1 1"/>
            <joint name="LLEG_HIP_P" range="-0.349066 1.5708" actuatorfrcrange="-100 100" axis="0 1 0"/>
            <body name="LLEG_LINK3" pos="0 0 -0.3535">
              <inertial pos="0 0.04 0" mass="5.1" diaginertia="1 1 1"/>
              <joint name="LLEG_HIP_Y" range="-0.5236 0.5236" actuatorfrcrange="-160 160"/>
              <body name="LLEG_LINK4">
                <inertial pos="0 0 -0.3" mass="7" diaginertia="1 1 1"/>
                <joint name="LLEG_KNEE" range="-2.095 0.7" actuatorfrcrange="-160 160" axis="0 1 0"/>
                <body name="LLEG_LINK5" pos="0 0 -0.3">
                  <inertial pos="-0.15 0 0" mass="2.5" diaginertia="1 1 1"/>
                  <joint name="LLEG_ANKLE_P" range="0 2.618" actuatorfrcrange="-300 300" axis="0 1 0"/>
                  <body name="l_ankle">
                    <inertial pos="0.28 0 -0.2" mass="1.9" diaginertia="1 1 1"/>
                    <joint name="LLEG_ANKLE_R" range="-1.27 0.68" actuatorfrcrange="-160 160" axis="1 0 0"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="WAIST_LINK1" pos="0 0 0.176">
          <inertial pos="0 0 -0.1" mass="6" diaginertia="1 1 1"/>
          <joint name="WAIST_P" range="-1.27 1.27" actuatorfrcrange="-30 30" axis="0 1 0"/>
          <body name="WAIST_LINK2">
            <inertial pos="0.11 0 0.25" mass="30" diaginertia="1 1 1"/>
            <joint name="WAIST_R" range="-1.27 1.27" actuatorfrcrange="-30 30" axis="1 0 0"/>
            <body name="torso" pos="0 0 0.35">
              <inertial pos="0 0 0" mass="13" diaginertia="1 1 1"/>
              <joint name="CHEST" range="-1.27 1.27" actuatorfrcrange="-30 30"/>
              <body name="RARM_LINK1" pos="0 -0.21 0">
                <inertial pos="0.1 0 0" mass="3" diaginertia="1 1 1"/>
                <joint name="RARM_SHOULDER_P" range="-1.5708 0.785398" actuatorfrcrange="-100 100" axis="0 1 0"/>
                <body name="RARM_LINK2">
                  <inertial pos="0 0 -0.1" mass="0.6" diaginertia="1 1 1"/>
                  <joint name="RARM_SHOULDER_R" range="0.00872665 2.87107" actuatorfrcrange="-100 100" axis="1 0 0"/>
                  <body name="RARM_LINK3" pos="0 0 -0.263">
                    <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>
                    <joint name="RARM_SHOULDER_Y" range="-2.42601 2.42601" actuatorfrcrange="-70 70"/>
                    <body name="RARM_LINK4">
                      <inertial pos="0 0 -0.3" mass="0.6" diaginertia="1 1 1"/>
                      <joint name="RARM_ELBOW" range="-2.23402 0.00349066" actuatorfrcrange="-70 70" axis="0 1 0"/>
                      <body name="RARM_LINK5" pos="0 0 -0.247">
                        <inertial pos="0 0 0.1" mass="0.4" diaginertia="1 1 1"/>
                        <joint name="RARM_WRIST_Y" range="-2.51327 2.51327" actuatorfrcrange="-20 20"/>
                        <body name="RARM_LINK6">
                          <inertial pos="-0.1 0 0" mass="0.4" diaginertia="1 1 1"/>
                          <joint name="RARM_WRIST_P" range="-1.37008 1.37008" actuatorfrcrange="-8 8" axis="0 1 0"/>
                          <body name="r_wrist">
                            <inertial pos="0 0 -0.1" mass="0.4" diaginertia="1 1 1"/>
                            <joint name="RARM_WRIST_R" range="-0.680678 0.680678" actuatorfrcrange="-8 8" axis="1 0 0"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
              <body name="LARM_LINK1" pos="0 0.21 0">
                <inertial pos="0.1 0 0" mass="3" diaginertia="1 1 1"/>
                <joint name="LARM_SHOULDER_P" range="-1.5708 0.785398" actuatorfrcrange="-100 100" axis="0 1 0"/>
                <body name="LARM_LINK2">
                  <inertial pos="0 0 -0.1" mass="0.6" diaginertia="1 1 1"/>
                  <joint name="LARM_SHOULDER_R" range="0.00872665 2.87107" actuatorfrcrange="-100 100" axis="1 0 0"/>
                  <body name="LARM_LINK3" pos="0 0 -0.263">
                    <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>
                    <joint name="LARM_SHOULDER_Y" range="-1.5708 0.785398" actuatorfrcrange="-100 100"/>
                    <body name="LARM_LINK4">
                      <inertial pos="0 0 -0.3" mass="0.6" diaginertia="1 1 1"/>
                      <joint name="LARM_ELBOW" range="-2.42601 2.42601" actuatorfrcrange="-70 70" axis="0 1 0"/>
                      <body name="LARM_LINK5" pos="0 0 -0.247">
                        <inertial pos="0 0 0.1" mass="0.4" diaginertia="1 1 1"/>
                        <joint name="LARM_WRIST_Y" range="-2.23402 0.00349066" actuatorfrcrange="-70 70"/>
                        <body name="LARM_LINK6">
                          <inertial pos="-0.1 0 0" mass="0.4" diaginertia="1 1 1"/>
                          <joint name="LARM_WRIST_P" range="-2.51327 2.51327" actuatorfrcrange="-20 20" axis="0 1 0"/>
                          <body name="l_wrist">
                            <inertial pos="0 0 -0.1" mass="0.4" diaginertia="1 1 1"/>
                            <joint name="LARM_WRIST_R" range="-1.37008 1.37008" actuatorfrcrange="-8 8" axis="1 0 0"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
