<!-- b1: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 b1_description/b1.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="b1_description">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base">
      <inertial pos="0 0 0" quat="0.880476 -0.115917 -0.364705 0.279848" mass="1e-06" diaginertia="1e-06 1e-06 1e-06"/>
      <body name="trunk">
        <inertial pos="0.008987 0.002243 0.003013" quat="0.00241752 0.690498 0.00395452 0.723319" mass="25" diaginertia="0.785078 0.756329 0.181841"/>
        <body name="imu_link">
          <inertial pos="0 0 0" quat="0.707107 0.707107 0 0" mass="0.001" diaginertia="0.0001 0.0001 1e-06"/>
        </body>
        <body name="FR_hip" pos="0.3455 -0.072 0">
          <inertial pos="-0.020298 -0.009758 0.000109" quat="0.515711 0.514255 0.484236 0.48487" mass="2.1" diaginertia="0.00879282 0.00606036 0.00404851"/>
          <joint name="FR_hip_joint" range="-0.75 0.75" actuatorfrcrange="-91.0035 91.0035" axis="1 0 0"/>
          <body name="FR_thigh" pos="0 -0.12675 0">
            <inertial pos="-0.000235 0.028704 -0.054169" quat="0.740241 -0.0365363 0.0756343 0.667074" mass="3.934" diaginertia="0.0469979 0.0445835 0.00759726"/>
            <joint name="FR_thigh_joint" range="-1 3.5" actuatorfrcrange="-93.33 93.33" axis="0 1 0"/>
            <body name="FR_calf" pos="0 0 -0.35">
              <inertial pos="0.005237 0 -0.202805" quat="0.707228 -0.00602575 -0.00605025 0.706934" mass="0.857" diaginertia="0.0151595 0.0150153 0.000371478"/>
              <joint name="FR_calf_joint" range="-2.6 -0.6" actuatorfrcrange="-140 140" axis="0 1 0"/>
              <body name="FR_foot" pos="0 0 -0.35">
                <inertial pos="0 0 0" mass="0.05" diaginertia="3.2e-05 3.2e-05 3.2e-05"/>
              </body>
            </body>
            <body name="FR_calf_rotor" pos="0 0.0519 0">
              <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.266" diaginertia="0.00091885 0.000485657 0.000485657"/>
            </body>
          </body>
          <body name="FR_thigh_rotor" pos="0 -0.00935 0">
            <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.266" diaginertia="0.00091885 0.000485657 0.000485657"/>
          </body>
        </body>
        <body name="FR_hip_rotor" pos="0.1955 -0.072 0">
          <inertial pos="0 0 0" mass="0.199" diaginertia="0.00039249 0.000219397 0.000219397"/>
        </body>
        <body name="FL_hip" pos="0.3455 0.072 0">
          <inertial pos="-0.020298 0.009758 0.000109" quat="0.48487 0.484236 0.514255 0.515711" mass="2.1" diaginertia="0.00879282 0.00606036 0.00404851"/>
          <joint name="FL_hip_joint" range="-0.75 0.75" actuatorfrcrange="-91.0035 91.0035" axis="1 0 0"/>
          <body name="FL_thigh" pos="0 0.12675 0">
            <inertial pos="-0.000235 -0.028704 -0.054169" quat="0.667074 0.0756343 -0.0365363 0.740241" mass="3.934" diaginertia="0.0469979 0.0445835 0.00759726"/>
            <joint name="FL_thigh_joint" range="-1 3.5" actuatorfrcrange="-93.33 93.33" axis="0 1 0"/>
            <body name="FL_calf" pos="0 0 -0.35">
              <inertial pos="0.005237 0 -0.202805" quat="0.707228 -0.00602575 -0.00605025 0.706934" mass="0.857" diaginertia="0.0151595 0.0150153 0.000371478"/>
              <joint name="FL_calf_joint" range="-2.6 -0.6" actuatorfrcrange="-140 140" axis="0 1 0"/>
              <body name="FL_foot" pos="0 0 -0.35">
                <inertial pos="0 0 0" mass="0.05" diaginertia="3.2e-05 3.2e-05 3.2e-05"/>
              </body>
            </body>
            <body name="FL_calf_rotor" pos="0 -0.0519 0">
              <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.266" diaginertia="0.00091885 0.000485657 0.000485657"/>
            </body>
          </body>
          <body name="FL_thigh_rotor" pos="0 0.00935 0">
            <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.266" diaginertia="0.00091885 0.000485657 0.000485657"/>
          </body>
        </body>
        <body name="FL_hip_rotor" pos="0.1955 0.072 0">
          <inertial pos="0 0 0" mass="0.199" diaginertia="0.00039249 0.000219397 0.000219397"/>
        </body>
        <body name="RR_hip" pos="-0.3455 -0.072 0">
          <inertial pos="0.020298 -0.009758 0.000109" quat="0.484236 0.48487 0.515711 0.514255" mass="2.1" diaginertia="0.00879282 0.00606036 0.00404851"/>
          <joint name="RR_hip_joint" range="-0.75 0.75" actuatorfrcrange="-91.0035 91.0035" axis="1 0 0"/>
          <body name="RR_thigh" pos="0 -0.12675 0">
            <inertial pos="-0.000235 0.028704 -0.054169" quat="0.740241 -0.0365363 0.0756343 0.667074" mass="3.934" diaginertia="0.0469979 0.0445835 0.00759726"/>
            <joint name="RR_thigh_joint" range="-1 3.5" actuatorfrcrange="-93.33 93.33" axis="0 1 0"/>
            <body name="RR_calf" pos="0 0 -0.35">
              <inertial pos="0.005237 0 -0.202805" quat="0.707228 -0.00602575 -0.00605025 0.706934" mass="0.857" diaginertia="0.0151595 0.0150153 0.000371478"/>
              <joint name="RR_calf_joint" range="-2.6 -0.6" actuatorfrcrange="-140 140" axis="0 1 0"/>
              <body name="RR_foot" pos="0 0 -0.35">
                <inertial pos="0 0 0" mass="0.05" diaginertia="3.2e-05 3.2e-05 3.2e-05"/>
              </body>
            </body>
            <body name="RR_calf_rotor" pos="0 0.0519 0">
              <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.266" diaginertia="0.00091885 0.000485657 0.000485657"/>
            </body>
          </body>
          <body name="RR_thigh_rotor" pos="0 -0.00935 0">
            <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.266" diaginertia="0.00091885 0.000485657 0.000485657"/>
          </body>
        </body>
        <body name="RR_hip_rotor" pos="-0.1955 -0.072 0">
          <inertial pos="0 0 0" mass="0.199" diaginertia="0.00039249 0.000219397 0.000219397"/>
        </body>
        <body name="RL_hip" pos="-0.3455 0.072 0">
          <inertial pos="0.020298 0.009758 0.000109" quat="0.514255 0.515711 0.48487 0.484236" mass="2.1" diaginertia="0.00879282 0.00606036 0.00404851"/>
          <joint name="RL_hip_joint" range="-0.75 0.75" actuatorfrcrange="-91.0035 91.0035" axis="1 0 0"/>
          <body name="RL_thigh" pos="0 0.12675 0">
            <inertial pos="-0.000235 -0.028704 -0.054169" quat="0.667074 0.0756343 -0.0365363 0.740241" mass="3.934" diaginertia="0.0469979 0.0445835 0.00759726"/>
            <joint name="RL_thigh_joint" range="-1 3.5" actuatorfrcrange="-93.33 93.33" axis="0 1 0"/>
            <body name="RL_calf" pos="0 0 -0.35">
              <inertial pos="0.005237 0 -0.202805" quat="0.707228 -0.00602575 -0.00605025 0.706934" mass="0.857" diaginertia="0.0151595 0.0150153 0.000371478"/>
              <joint name="RL_calf_joint" range="-2.6 -0.6" actuatorfrcrange="-140 140" axis="0 1 0"/>
              <body name="RL_foot" pos="0 0 -0.35">
                <inertial pos="0 0 0" mass="0.05" diaginertia="3.2e-05 3.2e-05 3.2e-05"/>
              </body>
            </body>
            <body name="RL_calf_rotor" pos="0 -0.0519 0">
              <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.266" diaginertia="0.00091885 0.000485657 0.000485657"/>
            </body>
          </body>
          <body name="RL_thigh_rotor" pos="0 0.00935 0">
            <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.266" diaginertia="0.00091885 0.000485657 0.000485657"/>
          </body>
        </body>
        <body name="RL_hip_rotor" pos="-0.1955 0.072 0">
          <inertial pos="0 0 0" mass="0.199" diaginertia="0.00039249 0.000219397 0.000219397"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
