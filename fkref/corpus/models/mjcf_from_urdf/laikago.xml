<!-- laikago: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 laikago_description/laikago.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="laikago">
  <compiler angle="radian"/>

  <worldbody>
    <body name="trunk">
      <inertial pos="0.002284 -4.1e-05 0.025165" quat="-0.00605949 0.710803 -0.00734309 0.703327" mass="13.733" diaginertia="0.254491 0.250684 0.0733281"/>
      <body name="FR_hip" pos="0.21935 -0.0875 0">
        <inertial pos="-0.001568 0.008134 0.000864" quat="0.629953 0.350191 0.35823 0.593462" mass="1.096" diaginertia="0.000983491 0.000885646 0.000800926"/>
        <joint name="FR_hip_joint" range="-1.0472 0.872665" actuatorfrcrange="-20 20" axis="1 0 0"/>
        <body name="FR_thigh_shoulder" pos="0 -0.059 0">
          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
        </body>
        <body name="FR_thigh" pos="0 -0.037 0">
          <inertial pos="-0.000482 -0.02001 -0.031996" quat="0.999848 0.00577976 -0.0153453 -0.00595156" mass="1.528" diaginertia="0.00992391 0.00928096 0.00177389"/>
          <joint name="FR_thigh_joint" range="-0.523599 3.92699" actuatorfrcrange="-55 55" axis="0 1 0"/>
          <body name="FR_calf" pos="0 0 -0.25">
            <inertial pos="-0.002196 -0.000381 -0.12338" quat="0.712765 0.000467484 -0.000119372 0.701402" mass="0.241" diaginertia="0.00619655 0.00618196 3.47683e-05"/>
            <joint name="FR_calf_joint" range="-2.77507 -0.610865" actuatorfrcrange="-55 55" axis="0 1 0"/>
            <body name="FR_foot" pos="0 0 -0.25">
              <inertial pos="0 0 0" mass="0.06" diaginertia="1.6854e-05 1.6854e-05 1.6854e-05"/>
            </body>
          </body>
        </body>
      </body>
      <body name="FL_hip" pos="0.21935 0.0875 0">
        <inertial pos="-0.001568 -0.008134 0.000864" quat="0.593462 0.35823 0.350191 0.629953" mass="1.096" diaginertia="0.000983491 0.000885646 0.000800926"/>
        <joint name="FL_hip_joint" range="-0.872665 1.0472" actuatorfrcrange="-20 20" axis="1 0 0"/>
        <body name="FL_thigh_shoulder" pos="0 0.059 0">
          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
        </body>
        <body name="FL_thigh" pos="0 0.037 0">
          <inertial pos="-0.000482 0.02001 -0.031996" quat="0.999848 -0.00577976 -0.0153453 0.00595156" mass="1.528" diaginertia="0.00992391 0.00928096 0.00177389"/>
          <joint name="FL_thigh_joint" range="-0.523599 3.92699" actuatorfrcrange="-55 55" axis="0 1 0"/>
          <body name="FL_calf" pos="0 0 -0.25">
            <inertial pos="-0.002196 -0.000381 -0.12338" quat="0.712765 0.000467484 -0.000119372 0.701402" mass="0.241" diaginertia="0.00619655 0.00618196 3.47683e-05"/>
            <joint name="FL_calf_joint" range="-2.77507 -0.610865" actuatorfrcrange="-55 55" axis="0 1 0"/>
            <body name="FL_foot" pos="0 0 -0.25">
              <inertial pos="0 0 0" mass="0.06" diaginertia="1.6854e-05 1.6854e-05 1.6854e-05"/>
            </body>
          </body>
        </body>
      </body>
      <body name="RR_hip" pos="-0.21935 -0.0875 0">
        <inertial pos="0.001568 0.008134 0.000864" quat="0.35823 0.593462 0.629953 0.350191" mass="1.096" diaginertia="0.000983491 0.000885646 0.000800926"/>
        <joint name="RR_hip_joint" range="-1.0472 0.872665" actuatorfrcrange="-20 20" axis="1 0 0"/>
        <body name="RR_thigh_shoulder" pos="0 -0.059 0">
          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
        </body>
        <body name="RR_thigh" pos="0 -0.037 0">
          <inertial pos="-0.000482 -0.02001 -0.031996" quat="0.999848 0.00577976 -0.0153453 -0.00595156" mass="1.528" diaginertia="0.00992391 0.00928096 0.00177389"/>
          <joint name="RR_thigh_joint" range="-0.523599 3.92699" actuatorfrcrange="-55 55" axis="0 1 0"/>
          <body name="RR_calf" pos="0 0 -0.25">
            <inertial pos="-0.002196 -0.000381 -0.12338" quat="0.712765 0.000467484 -0.000119372 0.701402" mass="0.241" diaginertia="0.00619655 0.00618196 3.47683e-05"/>
            <joint name="RR_calf_joint" range="-2.77507 -0.610865" actuatorfrcrange="-55 55" axis="0 1 0"/>
            <body name="RR_foot" pos="0 0 -0.25">
              <inertial pos="0 0 0" mass="0.06" diaginertia="1.6854e-05 1.6854e-05 1.6854e-05"/>
            </body>
          </body>
        </body>
      </body>
      <body name="RL_hip" pos="-0.21935 0.0875 0">
        <inertial pos="0.001568 -0.008134 0.000864" quat="0.350191 0.629953 0.593462 0.35823" mass="1.096" diaginertia="0.000983491 0.000885646 0.000800926"/>
        <joint name="RL_hip_joint" range="-0.872665 1.0472" actuatorfrcrange="-20 20" axis="1 0 0"/>
        <body name="RL_thigh_shoulder" pos="0 0.059 0">
          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
        </body>
        <body name="RL_thigh" pos="0 0.037 0">
          <inertial pos="-0.000482 0.02001 -0.031996" quat="0.999848 -0.00577976 -0.0153453 0.00595156" mass="1.528" diaginertia="0.00992391 0.00928096 0.00177389"/>
          <joint name="RL_thigh_joint" range="-0.523599 3.92699" actuatorfrcrange="-55 55" axis="0 1 0"/>
          <body name="RL_calf" pos="0 0 -0.25">
            <inertial pos="-0.002196 -0.000381 -0.12338" quat="0.712765 0.000467484 -0.000119372 0.701402" mass="0.241" diaginertia="0.00619655 0.00618196 3.47683e-05"/>
            <joint name="RL_calf_joint" range="-2.77507 -0.610865" actuatorfrcrange="-55 55" axis="0 1 0"/>
            <body name="RL_foot" pos="0 0 -0.25">
              <inertial pos="0 0 0" mass="0.06" diaginertia="1.6854e-05 1.6854e-05 1.6854e-05"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
