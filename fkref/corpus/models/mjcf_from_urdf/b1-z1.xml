<!-- b1-z1: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 b1_description/b1-z1.urdf (python -m fkref.corpus.mjcf_conversion) -->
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
        <body name="link00" pos="0.35 0 0.09">
          <inertial pos="-0.00334984 -0.00013615 0.0249584" quat="-0.00692206 0.682592 0.00133282 0.730766" mass="0.472475" diaginertia="0.000531375 0.000415207 0.000378658"/>
          <body name="link01" pos="0 0 0.0585">
            <inertial pos="2.47e-06 -0.00025198 0.0231717" quat="0.708578 0.705633 0.000281462 -0.000355928" mass="0.673326" diaginertia="0.00128328 0.000839362 0.000719308"/>
            <joint name="joint1" range="-2.61799 2.61799" actuatorfrcrange="-30 30" damping="1" frictionloss="1"/>
            <body name="link02" pos="0 0 0.045">
              <inertial pos="-0.110126 0.00240029 0.00158266" quat="0.00748059 0.707092 -0.0114473 0.70699" mass="1.19132" diaginertia="0.0246612 0.0243113 0.00100468"/>
              <joint name="joint2" range="0 2.96706" actuatorfrcrange="-60 60" damping="2" frictionloss="2" axis="0 1 0"/>
              <body name="link03" pos="-0.35 0 0">
                <inertial pos="0.106092 -0.00541815 0.0347638" quat="0.540557 0.443576 0.426318 0.573839" mass="0.839409" diaginertia="0.00954365 0.00938711 0.000558432"/>
                <joint name="joint3" range="-2.87979 0" actuatorfrcrange="-30 30" damping="1" frictionloss="1" axis="0 1 0"/>
                <body name="link04" pos="0.218 0 0.057">
                  <inertial pos="0.0436668 0.00364738 -0.00170192" quat="0.0390835 0.726445 -0.0526787 0.684087" mass="0.564046" diaginertia="0.000981656 0.00094053 0.000302655"/>
                  <joint name="joint4" range="-1.51844 1.51844" actuatorfrcrange="-30 30" damping="1" frictionloss="1" axis="0 1 0"/>
                  <body name="link05" pos="0.07 0 0">
                    <inertial pos="0.0312153 0 0.00646316" quat="0.462205 0.535209 0.537851 0.45895" mass="0.389385" diaginertia="0.000558961 0.000547317 0.000167332"/>
                    <joint name="joint5" range="-1.3439 1.3439" actuatorfrcrange="-30 30" damping="1" frictionloss="1"/>
                    <body name="link06" pos="0.0492 0 0">
                      <inertial pos="0.0241569 -0.00017355 -0.00143876" quat="0.998779 0.0457735 -0.00663717 0.0173548" mass="0.288758" diaginertia="0.00018333 0.000147464 0.000146786"/>
                      <joint name="joint6" range="-2.79253 2.79253" actuatorfrcrange="-30 30" damping="1" frictionloss="1" axis="1 0 0"/>
                      <body name="gripperStator" pos="0.051 0 0">
                        <inertial pos="0.0476443 -0.00035819 -0.00249162" quat="0.361646 0.6319 0.475432 0.493842" mass="0.526037" diaginertia="0.000686526 0.000682432 0.000366943"/>
                        <body name="gripperMover" pos="0.049 0 0">
                          <inertial pos="0.0132063 0.00476708 0.00380534" quat="0.0631093 0.669067 -0.0615783 0.737953" mass="0.276213" diaginertia="0.000359044 0.000270888 0.000172378"/>
                          <joint name="jointGripper" range="-1.5707 0" actuatorfrcrange="-30 30" damping="1" frictionloss="1" axis="0 1 0"/>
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
