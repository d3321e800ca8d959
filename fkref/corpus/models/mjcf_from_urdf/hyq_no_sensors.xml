<!-- hyq_no_sensors: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 hyq_description/hyq_no_sensors.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="hyq">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_link">
      <inertial pos="0 0 0" quat="0.880476 -0.115917 -0.364705 0.279848" mass="1e-06" diaginertia="1e-06 1e-06 1e-06"/>
      <body name="trunk">
        <inertial pos="0.056 0.0215 0.00358" quat="-0.00125124 0.697621 -0.00406098 0.716454" mass="60.96" diaginertia="9.20094 8.50167 1.56707"/>
        <body name="lf_hipassembly" pos="0.3735 0.207 0" quat="0 -0.707107 0 0.707107">
          <inertial pos="0.04263 0 0.16931" quat="0.703683 0.0121618 0.0127837 0.710295" mass="2.93" diaginertia="0.0548604 0.0507658 0.00565384"/>
          <joint name="lf_haa_joint" range="-1.22173 0.436332" actuatorfrcrange="-150 150" damping="0.1"/>
          <body name="lf_upperleg" pos="0.08 0 0" quat="0.707107 0.707107 0 0">
            <inertial pos="0.15074 -0.02625 0" quat="-0.0395619 0.706837 0.0493071 0.704546" mass="2.638" diaginertia="0.0281105 0.0275716 0.00329784"/>
            <joint name="lf_hfe_joint" range="-0.872665 1.22173" actuatorfrcrange="-150 150" damping="0.1"/>
            <body name="lf_lowerleg" pos="0.35 0 0">
              <inertial pos="0.1254 4e-05 -0.0001" quat="0.501504 0.500974 0.498601 0.498914" mass="0.881" diaginertia="0.0125603 0.01233 0.000469694"/>
              <joint name="lf_kfe_joint" range="-2.44346 -0.349066" actuatorfrcrange="-150 150" damping="0.1"/>
              <body name="lf_foot" pos="0.346 0 0" quat="0.5 0.5 -0.5 -0.5">
                <inertial pos="0 0 0" quat="0.880476 -0.115917 -0.364705 0.279848" mass="1e-06" diaginertia="1e-06 1e-06 1e-06"/>
              </body>
            </body>
          </body>
        </body>
        <body name="rf_hipassembly" pos="0.3735 -0.207 0" quat="0.707107 0 0.707107 0">
          <inertial pos="0.04263 0 -0.16931" quat="0.710295 -0.0127837 -0.0121618 0.703683" mass="2.93" diaginertia="0.0548604 0.0507658 0.00565384"/>
          <joint name="rf_haa_joint" range="-1.22173 0.436332" actuatorfrcrange="-150 150" damping="0.1"/>
          <body name="rf_upperleg" pos="0.08 0 0" quat="0.707107 -0.707107 0 0">
            <inertial pos="0.15074 -0.02625 0" quat="-0.0395619 0.706837 0.0493071 0.704546" mass="2.638" diaginertia="0.0281105 0.0275716 0.00329784"/>
            <joint name="rf_hfe_joint" range="-0.872665 1.22173" actuatorfrcrange="-150 150" damping="0.1"/>
            <body name="rf_lowerleg" pos="0.35 0 0">
              <inertial pos="0.1254 4e-05 -0.0001" quat="0.501504 0.500974 0.498601 0.498914" mass="0.881" diaginertia="0.0125603 0.01233 0.000469694"/>
              <joint name="rf_kfe_joint" range="-2.44346 -0.349066" actuatorfrcrange="-150 150" damping="0.1"/>
              <body name="rf_foot" pos="0.346 0 0" quat="0.5 0.5 -0.5 -0.5">
                <inertial pos="0 0 0" quat="0.880476 -0.115917 -0.364705 0.279848" mass="1e-06" diaginertia="1e-06 1e-06 1e-06"/>
              </body>
            </body>
          </body>
        </body>
        <body name="lh_hipassembly" pos="-0.3735 0.207 0" quat="0 -0.707107 0 0.707107">
          <inertial pos="0.04263 0 -0.16931" quat="0.710295 -0.0127837 -0.0121618 0.703683" mass="2.93" diaginertia="0.0548604 0.0507658 0.00565384"/>
          <joint name="lh_haa_joint" range="-1.22173 0.436332" actuatorfrcrange="-150 150" damping="0.1"/>
          <body name="lh_upperleg" pos="0.08 0 0" quat="0.707107 0.707107 0 0">
            <inertial pos="0.15074 0.02625 0" quat="0.0493071 0.704546 -0.0395619 0.706837" mass="2.638" diaginertia="0.0281105 0.0275716 0.00329784"/>
            <joint name="lh_hfe_joint" range="-1.22173 0.872665" actuatorfrcrange="-150 150" damping="0.1"/>
            <body name="lh_lowerleg" pos="0.35 0 0">
              <inertial pos="0.1254 -4e-05 0.0001" quat="0.498601 0.498914 0.501504 0.500974" mass="0.881" diaginertia="0.0125603 0.01233 0.000469694"/>
              <joint name="lh_kfe_joint" range="0.349066 2.44346" actuatorfrcrange="-150 150" damping="0.1"/>
              <body name="lh_foot" pos="0.346 0 0" quat="0.5 0.5 -0.5 -0.5">
                <inertial pos="0 0 0" quat="0.880476 -0.115917 -0.364705 0.279848" mass="1e-06" diaginertia="1e-06 1e-06 1e-06"/>
              </body>
            </body>
          </body>
        </body>
        <body name="rh_hipassembly" pos="-0.3735 -0.207 0" quat="0.707107 0 0.707107 0">
          <inertial pos="0.04263 0 0.16931" quat="0.703683 0.0121618 0.0127837 0.710295" mass="2.93" diaginertia="0.0548604 0.0507658 0.00565384"/>
          <joint name="rh_haa_joint" range="-1.22173 0.436332" actuatorfrcrange="-150 150" damping="0.1"/>
          <body name="rh_upperleg" pos="0.08 0 0" quat="0.707107 -0.707107 0 0">
            <inertial pos="0.15074 0.02625 0" quat="0.0493071 0.704546 -0.0395619 0.706837" mass="2.638" diaginertia="0.0281105 0.0275716 0.00329784"/>
            <joint name="rh_hfe_joint" range="-1.22173 0.872665" actuatorfrcrange="-150 150" damping="0.1"/>
            <body name="rh_lowerleg" pos="0.35 0 0">
              <inertial pos="0.1254 -4e-05 0.0001" quat="0.498601 0.498914 0.501504 0.500974" mass="0.881" diaginertia="0.0125603 0.01233 0.000469694"/>
              <joint name="rh_kfe_joint" range="0.349066 2.44346" actuatorfrcrange="-150 150" damping="0.1"/>
              <body name="rh_foot" pos="0.346 0 0" quat="0.5 0.5 -0.5 -0.5">
                <inertial pos="0 0 0" quat="0.880476 -0.115917 -0.364705 0.279848" mass="1e-06" diaginertia="1e-06 1e-06 1e-06"/>
              </body>
            </body>
          </body>
        </body>
        <body name="trunk_imu" pos="0.29 0 0.0999214" quat="0 0 -1 0">
          <inertial pos="-0.0002 0.0001 0.0011" mass="0.018" diaginertia="0 0 0"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
