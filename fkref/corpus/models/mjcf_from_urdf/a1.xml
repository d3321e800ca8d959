<!-- a1: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 a1_description/a1.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="a1">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base">
      <body name="trunk">
        <inertial pos="0 0.0041 -0.0005" quat="-0.00182565 0.706381 -0.000642083 0.707829" mass="6" diaginertia="0.0456544 0.0377999 0.0158531"/>
        <body name="imu_link">
          <inertial pos="0 0 0" mass="0.001" diaginertia="0.0001 0.0001 0.0001"/>
        </body>
        <body name="FR_hip" pos="0.1805 -0.047 0">
          <inertial pos="-0.003311 -0.000635 3.1e-05" quat="0.507528 0.506268 0.491507 0.494499" mass="0.696" diaginertia="0.000807752 0.00055293 0.000468983"/>
          <joint name="FR_hip_joint" range="-0.802851 0.802851" actuatorfrcrange="-33.5 33.5" axis="1 0 0"/>
          <body name="FR_thigh_shoulder" pos="0 -0.081 0">
            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
          </body>
          <body name="FR_thigh" pos="0 -0.0838 0">
            <inertial pos="-0.003237 0.022327 -0.027326" quat="0.999125 -0.00256401 -0.0409531 -0.00806092" mass="1.013" diaginertia="0.00555739 0.00513936 0.00133944"/>
            <joint name="FR_thigh_joint" range="-1.0472 4.18879" actuatorfrcrange="-33.5 33.5" axis="0 1 0"/>
            <body name="FR_calf" pos="0 0 -0.2">
              <inertial pos="0.006435 0 -0.107388" quat="0.706908 0.0167774 0.0167774 0.706908" mass="0.166" diaginertia="0.00301402 0.00300468 2.57217e-05"/>
              <joint name="FR_calf_joint" range="-2.69653 -0.916298" actuatorfrcrange="-33.5 33.5" axis="0 1 0"/>
              <body name="FR_foot" pos="0 0 -0.2">
                <inertial pos="0 0 0" mass="0.06" diaginertia="9.6e-06 9.6e-06 9.6e-06"/>
              </body>
            </body>
          </body>
        </body>
        <body name="FL_hip" pos="0.1805 0.047 0">
          <inertial pos="-0.003311 0.000635 3.1e-05" quat="0.494499 0.491507 0.506268 0.507528" mass="0.696" diaginertia="0.000807752 0.00055293 0.000468983"/>
          <joint name="FL_hip_joint" range="-0.802851 0.802851" actuatorfrcrange="-33.5 33.5" axis="1 0 0"/>
          <body name="FL_thigh_shoulder" pos="0 0.081 0">
            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
          </body>
          <body name="FL_thigh" pos="0 0.0838 0">
            <inertial pos="-0.003237 -0.022327 -0.027326" quat="0.999125 0.00256401 -0.0409531 0.00806092" mass="1.013" diaginertia="0.00555739 0.00513936 0.00133944"/>
            <joint name="FL_thigh_joint" range="-1.0472 4.18879" actuatorfrcrange="-33.5 33.5" axis="0 1 0"/>
            <body name="FL_calf" pos="0 0 -0.2">
              <inertial pos="0.006435 0 -0.107388" quat="0.706908 0.0167774 0.0167774 0.706908" mass="0.166" diaginertia="0.00301402 0.00300468 2.57217e-05"/>
              <joint name="FL_calf_joint" range="-2.69653 -0.916298" actuatorfrcrange="-33.5 33.5" axis="0 1 0"/>
              <body name="FL_foot" pos="0 0 -0.2">
                <inertial pos="0 0 0" mass="0.06" diaginertia="9.6e-06 9.6e-06 9.6e-06"/>
              </body>
            </body>
          </body>
        </body>
        <body name="RR_hip" pos="-0.1805 -0.047 0">
          <inertial pos="0.003311 -0.000635 3.1e-05" quat="0.491507 0.494499 0.507528 0.506268" mass="0.696" diaginertia="0.000807752 0.00055293 0.000468983"/>
          <joint name="RR_hip_joint" range="-0.802851 0.802851" actuatorfrcrange="-33.5 33.5" axis="1 0 0"/>
          <body name="RR_thigh_shoulder" pos="0 -0.081 0">
            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
          </body>
          <body name="RR_thigh" pos="0 -0.0838 0">
            <inertial pos="-0.003237 0.022327 -0.027326" quat="0.999125 -0.00256401 -0.0409531 -0.00806092" mass="1.013" diaginertia="0.00555739 0.00513936 0.00133944"/>
            <joint name="RR_thigh_joint" range="-1.0472 4.18879" actuatorfrcrange="-33.5 33.5" axis="0 1 0"/>
            <body name="RR_calf" pos="0 0 -0.2">
              <inertial pos="0.006435 0 -0.107388" quat="0.706908 0.0167774 0.0167774 0.706908" mass="0.166" diaginertia="0.00301402 0.00300468 2.57217e-05"/>
              <joint name="RR_calf_joint" range="-2.69653 -0.916298" actuatorfrcrange="-33.5 33.5" axis="0 1 0"/>
              <body name="RR_foot" pos="0 0 -0.2">
                <inertial pos="0 0 0" mass="0.06" diaginertia="9.6e-06 9.6e-06 9.6e-06"/>
              </body>
            </body>
          </body>
        </body>
        <body name="RL_hip" pos="-0.1805 0.047 0">
          <inertial pos="0.003311 0.000635 3.1e-05" quat="0.506268 0.507528 0.494499 0.491507" mass="0.696" diaginertia="0.000807752 0.00055293 0.000468983"/>
          <joint name="RL_hip_joint" range="-0.802851 0.802851" actuatorfrcrange="-33.5 33.5" axis="1 0 0"/>
          <body name="RL_thigh_shoulder" pos="0 0.081 0">
            <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
          </body>
          <body name="RL_thigh" pos="0 0.0838 0">
            <inertial pos="-0.003237 -0.022327 -0.027326" quat="0.999125 0.00256401 -0.0409531 0.00806092" mass="1.013" diaginertia="0.00555739 0.00513936 0.00133944"/>
            <joint name="RL_thigh_joint" range="-1.0472 4.18879" actuatorfrcrange="-33.5 33.5" axis="0 1 0"/>
            <body name="RL_calf" pos="0 0 -0.2">
              <inertial pos="0.006435 0 -0.107388" quat="0.706908 0.0167774 0.0167774 0.706908" mass="0.166" diaginertia="0.00301402 0.00300468 2.57217e-05"/>
              <joint name="RL_calf_joint" range="-2.69653 -0.916298" actuatorfrcrange="-33.5 33.5" axis="0 1 0"/>
              <body name="RL_foot" pos="0 0 -0.2">
                <inertial pos="0 0 0" mass="0.06" diaginertia="9.6e-06 9.6e-06 9.6e-06"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
