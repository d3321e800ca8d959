<!-- anymal-anymal_b_simple: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 anymal_b_simple_description/anymal.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="anymal">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base">
      <inertial pos="0 0 0" quat="0.880476 -0.115917 -0.364705 0.279848" mass="1e-06" diaginertia="1e-06 1e-06 1e-06"/>
      <body name="base_inertia">
        <inertial pos="-0.00196056 -0.00141322 0.0502071" quat="0.522436 0.475114 0.521014 0.479449" mass="16.7935" diaginertia="0.639559 0.624031 0.217374"/>
      </body>
      <body name="LF_HIP" pos="0.277 0.116 0">
        <inertial pos="0.0645163 -0.0037871 -0.000152184" quat="0.996866 0.0379822 0.0252009 -0.0646548" mass="1.42462" diaginertia="0.00243341 0.00230249 0.00197758"/>
        <joint name="LF_HAA" range="-9.42 9.42" actuatorfrcrange="-80 80" axis="1 0 0"/>
        <body name="LF_THIGH" pos="0.0635 0.041 0">
          <inertial pos="-0.00389797 0.0542266 -0.214583" quat="0.74395 -0.0633414 0.0362707 0.664237" mass="1.63498" diaginertia="0.0122697 0.0120427 0.00228302"/>
          <joint name="LF_HFE" range="-9.42 9.42" actuatorfrcrange="-80 80" axis="0 1 0"/>
          <body name="LF_SHANK" pos="0 0.109 -0.25">
            <inertial pos="0.0308169 -0.00461723 0.000893126" quat="0.466209 0.472113 0.54007 0.517767" mass="0.207204" diaginertia="0.000683115 0.000545293 0.000203383"/>
            <joint name="LF_KFE" range="-9.42 9.42" actuatorfrcrange="-80 80" axis="0 1 0"/>
            <body name="LF_ADAPTER" pos="0.1 -0.02 0">
              <inertial pos="-8.66e-10 -1.472e-09 -0.244346" quat="0.464004 -3.41275e-10 -6.59526e-09 0.885833" mass="0.140171" diaginertia="0.00159939 0.00159939 5.44232e-05"/>
              <body name="LF_FOOT" pos="0 0 -0.32125">
                <inertial pos="0 0 0" mass="0.001" diaginertia="4.9e-07 4.9e-07 4.9e-07"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="RF_HIP" pos="0.277 -0.116 0">
        <inertial pos="0.0645163 0.0037871 -0.000152184" quat="0.996866 -0.0379822 0.0252009 0.0646548" mass="1.42462" diaginertia="0.00243341 0.00230249 0.00197758"/>
        <joint name="RF_HAA" range="-9.42 9.42" actuatorfrcrange="-80 80" axis="1 0 0"/>
        <body name="RF_THIGH" pos="0.0635 -0.041 0">
          <inertial pos="-0.00389797 -0.0542266 -0.214583" quat="0.664237 0.0362707 -0.0633414 0.74395" mass="1.63498" diaginertia="0.0122697 0.0120427 0.00228302"/>
          <joint name="RF_HFE" range="-9.42 9.42" actuatorfrcrange="-80 80" axis="0 1 0"/>
          <body name="RF_SHANK" pos="0 -0.109 -0.25">
            <inertial pos="0.0308169 0.00461723 0.000893126" quat="0.517767 0.54007 0.472113 0.466209" mass="0.207204" diaginertia="0.000683115 0.000545293 0.000203383"/>
            <joint name="RF_KFE" range="-9.42 9.42" actuatorfrcrange="-80 80" axis="0 1 0"/>
            <body name="RF_ADAPTER" pos="0.1 0.02 0">
              <inertial pos="-8.66e-10 -1.472e-09 -0.244346" quat="0.464004 -3.41275e-10 -6.59526e-09 0.885833" mass="0.140171" diaginertia="0.00159939 0.00159939 5.44232e-05"/>
              <body name="RF_FOOT" pos="0 0 -0.32125">
                <inertial pos="0 0 0" mass="0.001" diaginertia="4.9e-07 4.9e-07 4.9e-07"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="LH_HIP" pos="-0.277 0.116 0">
        <inertial pos="-0.0645163 -0.0037871 -0.000152184" quat="0.996866 0.0379822 -0.0252009 0.0646548" mass="1.42462" diaginertia="0.00243341 0.00230249 0.00197758"/>
        <joint name="LH_HAA" range="-9.42 9.42" actuatorfrcrange="-80 80" axis="1 0 0"/>
        <body name="LH_THIGH" pos="-0.0635 0.041 0">
          <inertial pos="0.00389797 0.0542266 -0.214583" quat="0.664237 -0.0362707 0.0633414 0.74395" mass="1.63498" diaginertia="0.0122697 0.0120427 0.00228302"/>
          <joint name="LH_HFE" range="-9.42 9.42" actuatorfrcrange="-80 80" axis="0 1 0"/>
          <body name="LH_SHANK" pos="0 0.109 -0.25">
            <inertial pos="-0.0308169 -0.00461723 0.000893126" quat="0.54007 0.517767 0.466209 0.472113" mass="0.207204" diaginertia="0.000683115 0.000545293 0.000203383"/>
            <joint name="LH_KFE" range="-9.42 9.42" actuatorfrcrange="-80 80" axis="0 1 0"/>
            <body name="LH_ADAPTER" pos="-0.1 -0.02 0">
              <inertial pos="-8.66e-10 -1.472e-09 -0.244346" quat="0.464004 -3.41275e-10 -6.59526e-09 0.885833" mass="0.140171" diaginertia="0.00159939 0.00159939 5.44232e-05"/>
              <body name="LH_FOOT" pos="0 0 -0.32125">
                <inertial pos="0 0 0" mass="0.001" diaginertia="4.9e-07 4.9e-07 4.9e-07"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="RH_HIP" pos="-0.277 -0.116 0">
        <inertial pos="-0.0645163 0.0037871 -0.000152184" quat="0.996866 -0.0379822 -0.0252009 -0.0646548" mass="1.42462" diaginertia="0.00243341 0.00230249 0.00197758"/>
        <joint name="RH_HAA" range="-9.42 9.42" actuatorfrcrange="-80 80" axis="1 0 0"/>
        <body name="RH_THIGH" pos="-0.0635 -0.041 0">
          <inertial pos="0.00389797 -0.0542266 -0.214583" quat="0.74395 0.0633414 -0.0362707 0.664237" mass="1.63498" diaginertia="0.0122697 0.0120427 0.00228302"/>
          <joint name="RH_HFE" range="-9.42 9.42" actuatorfrcrange="-80 80" axis="0 1 0"/>
          <body name="RH_SHANK" pos="0 -0.109 -0.25">
            <inertial pos="-0.0308169 0.00461723 0.000893126" quat="0.472113 0.466209 0.517767 0.54007" mass="0.207204" diaginertia="0.000683115 0.000545293 0.000203383"/>
            <joint name="RH_KFE" range="-9.42 9.42" actuatorfrcrange="-80 80" axis="0 1 0"/>
            <body name="RH_ADAPTER" pos="-0.1 0.02 0">
              <inertial pos="-8.66e-10 -1.472e-09 -0.244346" quat="0.464004 -3.41275e-10 -6.59526e-09 0.885833" mass="0.140171" diaginertia="0.00159939 0.00159939 5.44232e-05"/>
              <body name="RH_FOOT" pos="0 0 -0.32125">
                <inertial pos="0 0 0" mass="0.001" diaginertia="4.9e-07 4.9e-07 4.9e-07"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="imu_link" pos="0.038 0.06245 0.1837" quat="0 0 1 0">
        <inertial pos="0 0 0" quat="0.707107 0 0 0.707107" mass="0.05" diaginertia="2.80333e-05 1.60333e-05 1.60333e-05"/>
      </body>
    </body>
  </worldbody>
</mujoco>
