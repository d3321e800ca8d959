<!-- alexander_v1.lowerBodyOnly: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 alexander_description/alexander_v1.lowerBodyOnly.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="Alexander">
  <compiler angle="radian"/>

  <worldbody>
    <body name="PELVIS_LINK">
      <inertial pos="-0.0835429 5.291e-05 -0.0348483" quat="0.00216323 0.70929 0.00172155 0.704911" mass="7.7" diaginertia="0.0486439 0.041972 0.0277872"/>
      <body name="TORSO_LINK" pos="0 0 0.018">
        <inertial pos="-0.034 0 0.297" quat="0.996198 0.00179023 -0.0870838 0.00183072" mass="2.1327" diaginertia="0.0397395 0.034464 0.0160105"/>
        <joint name="SPINE_Z" range="-0.523599 0.523599" actuatorfrcrange="-150 150" damping="0.05"/>
      </body>
      <body name="LEFT_HIP_X_LINK" pos="-0.162 0.0595 -0.015">
        <inertial pos="0.0435091 0.0870861 -0.0352576" quat="0.0154097 0.621228 0.504703 0.59926" mass="1.933" diaginertia="0.00490891 0.00438175 0.00346328"/>
        <joint name="LEFT_HIP_X" range="-0.349066 0.872665" actuatorfrcrange="-150 150" damping="0.05" axis="1 0 0"/>
        <body name="LEFT_HIP_Z_LINK" pos="0.06 0.1 -0.08">
          <inertial pos="0.045496 -0.00525571 -0.00937454" quat="0.884977 0.029333 -0.365836 0.286565" mass="0.777" diaginertia="0.00419114 0.00334329 0.0022791"/>
          <joint name="LEFT_HIP_Z" range="-0.349066 1.0472" actuatorfrcrange="-60 60" damping="0.05"/>
          <body name="LEFT_THIGH" pos="0.1045 -0.0573 -0.0525">
            <inertial pos="0.014173 0.0326878 -0.105483" quat="0.685616 -0.0711963 -0.0249613 0.724044" mass="8.2" diaginertia="0.10328 0.0993547 0.0280336"/>
            <joint name="LEFT_HIP_Y" range="-2.61799 0.785398" actuatorfrcrange="-200 200" damping="0.05" axis="0 1 0"/>
            <body name="LEFT_SHIN" pos="0 0.018 -0.32">
              <inertial pos="0.0380796 -0.00108105 -0.1241" quat="0.638816 0.0331777 0.0277642 0.768142" mass="7.4" diaginertia="0.123424 0.119315 0.020378"/>
              <joint name="LEFT_KNEE_Y" range="0 2.44521" actuatorfrcrange="-200 200" damping="0.05" axis="0 1 0"/>
              <body name="LEFT_ANKLE_Y_LINK" pos="0 0 -0.41">
                <inertial pos="2.94e-07 2.22e-07 -0.00462997" quat="0.499968 0.499979 -0.500022 0.500031" mass="0.0497244" diaginertia="1.82415e-05 1.70786e-05 7.03642e-06"/>
                <joint name="LEFT_ANKLE_Y" range="-1.0472 0.523599" actuatorfrcrange="-180 180" damping="0.05" axis="0 1 0"/>
                <body name="LEFT_FOOT" pos="0 0 -0.012">
                  <inertial pos="0.0379337 -2.19e-06 -0.0443663" quat="-0.00538631 0.751113 -0.00945852 0.660084" mass="1.26428" diaginertia="0.00405047 0.0037969 0.0012479"/>
                  <joint name="LEFT_ANKLE_X" range="-0.436332 0.436332" actuatorfrcrange="-90 90" damping="0.05" axis="1 0 0"/>
                  <body name="LEFT_FOOT_IMU_LINK" pos="-0.0357553 0.0118018 -0.0497971" quat="0.707107 0 0 0.707107">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                </body>
              </body>
              <body name="LEFT_SHIN_IMU_LINK" pos="0.0565512 0.00084826 -0.156648" quat="0.539983 0.456529 -0.456529 -0.539982">
                <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
              </body>
            </body>
            <body name="LEFT_THIGH_IMU_LINK" pos="0.10004 0.03746 -0.21194" quat="0.468066 0.530014 0.530014 0.468066">
              <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
            </body>
          </body>
        </body>
        <body name="LEFT_HIP_X_IMU_LINK" pos="-0.0192231 0.10145 -0.0148879" quat="0.5 -0.5 -0.5 0.5">
          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
        </body>
      </body>
      <body name="RIGHT_HIP_X_LINK" pos="-0.162 -0.0595 -0.015">
        <inertial pos="0.0435196 -0.0868894 -0.0352536" quat="-0.0207108 0.613875 -0.510705 0.601588" mass="1.933" diaginertia="0.0049076 0.00439583 0.00344783"/>
        <joint name="RIGHT_HIP_X" range="-0.872665 0.349066" actuatorfrcrange="-150 150" damping="0.05" axis="1 0 0"/>
        <body name="RIGHT_HIP_Z_LINK" pos="0.06 -0.1 -0.08">
          <inertial pos="0.0454927 0.00525784 -0.00937505" quat="0.884951 -0.0295111 -0.365815 -0.286654" mass="0.777" diaginertia="0.00419086 0.00334348 0.00227885"/>
          <joint name="RIGHT_HIP_Z" range="-1.0472 0.349066" actuatorfrcrange="-60 60" damping="0.05"/>
          <body name="RIGHT_THIGH" pos="0.1045 0.0573 -0.0525">
            <inertial pos="0.0141185 -0.0328239 -0.105428" quat="0.733798 -0.0248363 -0.0710024 0.67519" mass="8.2" diaginertia="0.103337 0.0994474 0.0280219"/>
            <joint name="RIGHT_HIP_Y" range="-2.61799 0.785398" actuatorfrcrange="-200 200" damping="0.05" axis="0 1 0"/>
            <body name="RIGHT_SHIN" pos="0 -0.018 -0.32">
              <inertial pos="0.0380765 0.00113375 -0.124088" quat="0.774016 0.0311966 0.0347142 0.631444" mass="7.4" diaginertia="0.121554 0.11783 0.020058"/>
              <joint name="RIGHT_KNEE_Y" range="0 2.44521" actuatorfrcrange="-200 200" damping="0.05" axis="0 1 0"/>
              <body name="RIGHT_ANKLE_Y_LINK" pos="0 0 -0.41">
                <inertial pos="2.94e-07 2.22e-07 -0.00462997" quat="0.499968 0.499979 -0.500022 0.500031" mass="0.0497244" diaginertia="1.82415e-05 1.70786e-05 7.03642e-06"/>
                <joint name="RIGHT_ANKLE_Y" range="-1.0472 0.523599" actuatorfrcrange="-180 180" damping="0.05" axis="0 1 0"/>
                <body name="RIGHT_FOOT" pos="0 0 -0.012">
                  <inertial pos="0.0379337 -2.19e-06 -0.0443663" quat="-0.00538631 0.751113 -0.00945852 0.660084" mass="1.26428" diaginertia="0.00405047 0.0037969 0.0012479"/>
                  <joint name="RIGHT_ANKLE_X" range="-0.436332 0.436332" actuatorfrcrange="-90 90" damping="0.05" axis="1 0 0"/>
                  <body name="RIGHT_FOOT_IMU_LINK" pos="-0.0357553 0.0118018 -0.0497971" quat="0.707107 0 0 0.707107">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                </body>
              </body>
              <body name="RIGHT_SHIN_IMU_LINK" pos="0.0567303 -0.00875818 -0.15675" quat="0.539983 0.456529 -0.456529 -0.539982">
                <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
              </body>
            </body>
            <body name="RIGHT_THIGH_IMU_LINK" pos="0.100036 -0.0335418 -0.211942" quat="0.468066 0.530014 0.530014 0.468066">
              <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
            </body>
          </body>
        </body>
        <body name="RIGHT_HIP_X_IMU_LINK" pos="-0.0192231 -0.0769499 -0.0148879" quat="0.5 -0.5 -0.5 0.5">
          <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
        </body>
      </body>
      <body name="PELVIS_STIM_IMU_LINK" pos="-0.0868772 0.0122503 -0.0805147" quat="0.707107 0 0 0.707107">
        <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
