<!-- kinova: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 kinova_description/kinova.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="kinova">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base">
      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
      <body name="j2s6s200_link_base" quat="0.707107 0 0 0.707107">
        <inertial pos="0 0 0.1255" mass="0.46784" diaginertia="0.000951271 0.000951271 0.000374272"/>
        <body name="j2s6s200_link_1" pos="0 0 0.15675" quat="0 0 1 0">
          <inertial pos="0 -0.002 -0.0605" mass="0.7477" diaginertia="0.00152032 0.00152032 0.00059816"/>
          <joint name="j2s6s200_joint_1" actuatorfrcrange="-40 40" limited="false"/>
          <body name="j2s6s200_link_2" pos="0 0.0016 -0.11875" quat="0 0 -0.707107 0.707107">
            <inertial pos="0 -0.2065 -0.01" quat="0.707107 0.707107 0 0" mass="0.99" diaginertia="0.0105022 0.0105022 0.000792"/>
            <joint name="j2s6s200_joint_2" range="0.820305 5.46288" actuatorfrcrange="-80 80"/>
            <body name="j2s6s200_link_3" pos="0 -0.41 0" quat="0 0 1 0">
              <inertial pos="0 0.081 -0.0086" quat="0.707107 0.707107 0 0" mass="0.6763" diaginertia="0.00142022 0.00142022 0.000304335"/>
              <joint name="j2s6s200_joint_3" range="0.331613 5.95157" actuatorfrcrange="-40 40"/>
              <body name="j2s6s200_link_4" pos="0 0.2073 -0.0114" quat="0 0 -0.707107 0.707107">
                <inertial pos="0 0.00288489 -0.0541933" mass="0.463" diaginertia="0.000432132 0.000432132 9.26e-05"/>
                <joint name="j2s6s200_joint_4" actuatorfrcrange="-20 20" limited="false"/>
                <body name="j2s6s200_link_5" pos="0 0 -0.10375" quat="0 0 0.707107 0.707107">
                  <inertial pos="0 0.0497209 -0.00285628" quat="0.707107 0.707107 0 0" mass="0.463" diaginertia="0.000432132 0.000432132 9.26e-05"/>
                  <joint name="j2s6s200_joint_5" range="0.523599 5.75959" actuatorfrcrange="-20 20"/>
                  <body name="j2s6s200_link_6" pos="0 0.10375 0" quat="0 0 -0.707107 0.707107">
                    <inertial pos="0 0 -0.06" quat="0.5 0.5 -0.5 0.5" mass="0.99" diaginertia="0.0005816 0.000345324 0.000345324"/>
                    <joint name="j2s6s200_joint_6" actuatorfrcrange="-20 20" limited="false"/>
                    <body name="j2s6s200_end_effector" pos="0 0 -0.16" quat="0 0.707107 0 -0.707107">
                      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                    </body>
                    <body name="j2s6s200_link_finger_1" pos="-0.0025 0.03095 -0.11482" quat="0.314405 -0.633364 -0.314405 0.633364">
                      <inertial pos="0.022 0 0" mass="0.01" diaginertia="7.89997e-07 7.89997e-07 8e-08"/>
                      <body name="j2s6s200_link_finger_tip_1" pos="0.044 -0.003 0">
                        <inertial pos="0.022 0 0" mass="0.01" diaginertia="7.89997e-07 7.89997e-07 8e-08"/>
                      </body>
                    </body>
                    <body name="j2s6s200_link_finger_2" pos="-0.0025 -0.03095 -0.11482" quat="0.633364 -0.314405 0.633364 -0.314405">
                      <inertial pos="0.022 0 0" mass="0.01" diaginertia="7.89997e-07 7.89997e-07 8e-08"/>
                      <body name="j2s6s200_link_finger_tip_2" pos="0.044 -0.003 0">
                        <inertial pos="0.022 0 0" mass="0.01" diaginertia="7.89997e-07 7.89997e-07 8e-08"/>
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
