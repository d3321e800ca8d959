<!-- hextilt_flying_arm_5: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 hextilt_description/hextilt_flying_arm_5.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="hextilt_flying_arm_5">
  <compiler angle="radian"/>

  <worldbody>
    <body name="hextilt__base_link">
      <inertial pos="-0.0054412 0.003948 -0.0087555" quat="-0.143432 0.692296 0.144957 0.6922" mass="1.0194" diaginertia="0.00292811 0.001596 0.00158779"/>
      <body name="flying_arm_5__base_link" pos="0 0 -0.0516">
        <inertial pos="5.4471e-05 0.00055544 0.0045971" quat="0.707123 0.707091 -0.000244695 0.000261983" mass="0.27973" diaginertia="0.00010284 9.2151e-05 7.9509e-05"/>
        <body name="flying_arm_5__link_1" quat="0.499998 0.5 0.5 -0.500002">
          <inertial pos="0.097289 5.2467e-05 -0.012147" quat="-2.3748e-08 0.712952 -2.23411e-08 0.701213" mass="0.12284" diaginertia="0.000236299 0.00021635 2.37874e-05"/>
          <joint name="flying_arm_5__j_base_link_link_1" range="-1.6708 1.6708" actuatorfrcrange="-1 1" damping="0.1" frictionloss="0.1"/>
          <body name="flying_arm_5__link_2" pos="0.132 0 0">
            <inertial pos="0.043238 2.4308e-05 -0.0087926" quat="-0.00123991 0.689095 -0.00118893 0.724669" mass="0.11474" diaginertia="5.24473e-05 4.77469e-05 1.16368e-05"/>
            <joint name="flying_arm_5__j_link_1_link_2" range="-1.6708 1.6708" actuatorfrcrange="-1 1" damping="0.1" frictionloss="0.1"/>
            <body name="flying_arm_5__link_3" pos="0.075 0 0">
              <inertial pos="0.00020827 -0.0031223 -0.011966" quat="0.497442 0.550054 0.444173 0.502696" mass="0.068772" diaginertia="7.24929e-06 7.10249e-06 6.82502e-06"/>
              <joint name="flying_arm_5__j_link_2_link_3" range="-1.6708 1.6708" actuatorfrcrange="-0.3 0.3" damping="0.1" frictionloss="0.1"/>
              <body name="flying_arm_5__link_4" pos="0 0 -0.011925" quat="0.707105 0.707108 0 0">
                <inertial pos="0.026125 2.9724e-09 0.0016875" quat="0.707107 -6.90426e-05 -0.00023361 0.707106" mass="0.05914" diaginertia="2.472e-05 2.2712e-05 1.0444e-05"/>
                <joint name="flying_arm_5__j_link_3_link_4" range="-1.6708 1.6708" actuatorfrcrange="-0.3 0.3" damping="0.1" frictionloss="0.1"/>
                <body name="flying_arm_5__link_5" pos="0.034 0 -0.00025" quat="0.499998 0.5 0.500002 0.5">
                  <inertial pos="0 0 0.025817" quat="0.5 0.5 0.5 0.5" mass="0.021791" diaginertia="1.5446e-05 1.0818e-05 7.9107e-06"/>
                  <joint name="flying_arm_5__j_link_4_link_5" range="-1.6708 1.6708" actuatorfrcrange="-0.3 0.3" damping="0.1" frictionloss="0.1"/>
                  <body name="flying_arm_5__gripper" pos="0 0 0.06">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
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
