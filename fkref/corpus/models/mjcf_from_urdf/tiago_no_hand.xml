<!-- tiago_no_hand: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 tiago_description/tiago_no_hand.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="tiago">
  <compiler angle="radian"/>

  <worldbody>
    <body name="base_footprint">
      <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
      <body name="base_link" pos="0 0 0.0985">
        <inertial pos="-1.06e-06 1.09e-06 3.87e-05" quat="0.0376483 0.698692 -0.0458148 0.712961" mass="28.2665" diaginertia="0.550983 0.483441 0.465118"/>
        <body name="base_antenna_left_link" pos="-0.201 0.1062 0.195">
          <inertial pos="0 0 0" quat="0.595646 0.6949 0.196717 0.351599" mass="1e-06" diaginertia="4.19599e-08 4.19599e-08 4.19599e-08"/>
        </body>
        <body name="base_antenna_right_link" pos="-0.201 -0.1062 0.195">
          <inertial pos="0 0 0" quat="0.595646 0.6949 0.196717 0.351599" mass="1e-06" diaginertia="4.19599e-08 4.19599e-08 4.19599e-08"/>
        </body>
        <body name="base_imu_link" pos="0.10171 0 0.11282" quat="0 -0.707107 0.707107 0">
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-06 1e-06 1e-06"/>
        </body>
        <body name="wheel_right_link" pos="0 -0.2022 0" quat="0.707107 -0.707107 0 0">
          <inertial pos="0 0 -0.00207" quat="0.296456 0.641959 -0.296458 0.641963" mass="1.82362" diaginertia="0.0083924 0.00499747 0.00499738"/>
          <joint name="wheel_right_joint" actuatorfrcrange="-6 6" limited="false"/>
        </body>
        <body name="wheel_left_link" pos="0 0.2022 0" quat="0.707107 -0.707107 0 0">
          <inertial pos="0 0 0.00207" quat="0.641959 0.296456 -0.641963 0.296458" mass="1.82362" diaginertia="0.0083924 0.00499747 0.00499738"/>
          <joint name="wheel_left_joint" actuatorfrcrange="-6 6" limited="false"/>
        </body>
        <body name="caster_front_right_1_link" pos="0.1695 -0.102 -0.0335">
          <inertial pos="-0.01108 3e-05 -0.03" quat="0.971571 0.000122007 -0.236725 -0.00320738" mass="0.101" diaginertia="3.16528e-05 2.76705e-05 1.34176e-05"/>
          <body name="caster_front_right_2_link" pos="-0.016 0 -0.04" quat="0.707107 -0.707107 0 0">
            <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.03677" diaginertia="1.282e-05 7.55221e-06 7.55221e-06"/>
          </body>
        </body>
        <body name="caster_front_left_1_link" pos="0.1695 0.102 -0.0335">
          <inertial pos="-0.01108 3e-05 -0.03" quat="0.971571 0.000122007 -0.236725 -0.00320738" mass="0.101" diaginertia="3.16528e-05 2.76705e-05 1.34176e-05"/>
          <body name="caster_front_left_2_link" pos="-0.016 0 -0.04" quat="0.707107 -0.707107 0 0">
            <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.03677" diaginertia="1.282e-05 7.55221e-06 7.55221e-06"/>
          </body>
        </body>
        <body name="caster_back_right_1_link" pos="-0.1735 -0.102 -0.0335">
          <inertial pos="-0.01108 3e-05 -0.03" quat="0.971571 0.000122007 -0.236725 -0.00320738" mass="0.101" diaginertia="3.16528e-05 2.76705e-05 1.34176e-05"/>
          <body name="caster_back_right_2_link" pos="-0.016 0 -0.04" quat="0.707107 -0.707107 0 0">
            <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.03677" diaginertia="1.282e-05 7.55221e-06 7.55221e-06"/>
          </body>
        </body>
        <body name="caster_back_left_1_link" pos="-0.1735 0.102 -0.0335">
          <inertial pos="-0.01108 3e-05 -0.03" quat="0.971571 0.000122007 -0.236725 -0.00320738" mass="0.101" diaginertia="3.16528e-05 2.76705e-05 1.34176e-05"/>
          <body name="caster_back_left_2_link" pos="-0.016 0 -0.04" quat="0.707107 -0.707107 0 0">
            <inertial pos="0 0 0" quat="0.5 0.5 -0.5 0.5" mass="0.03677" diaginertia="1.282e-05 7.55221e-06 7.55221e-06"/>
          </body>
        </body>
        <body name="torso_fixed_link" pos="-0.062 0 0.193">
          <inertial pos="0.02435 -0.00464 0.159" quat="0.713821 0.0267971 0.0289805 0.699215" mass="14.0136" diaginertia="0.405784 0.385331 0.0750672"/>
          <body name="torso_lift_link" pos="0 0 0.597">
            <inertial pos="0.04361 -0.00116 -0.17334" quat="0.562536 0.0400112 -0.00365739 0.825796" mass="6.93198" diaginertia="0.250465 0.244703 0.0893652"/>
            <joint name="torso_lift_joint" type="slide" range="0 0.35" actuatorfrcrange="-2000 2000" damping="1000"/>
            <body name="head_1_link" pos="0.182 0 0">
              <inertial pos="-0.00508 0.00237 0.07229" quat="0.688669 -0.0973979 -0.101834 0.711251" mass="0.6222" diaginertia="0.00140223 0.00121968 0.000861083"/>
              <joint name="head_1_joint" range="-1.309 1.309" actuatorfrcrange="-5.197 5.197" damping="0.5" frictionloss="1"/>
              <body name="head_2_link" pos="0.005 0 0.098" quat="0.707107 0.707107 0 0">
                <inertial pos="0.047 0.05542 0.00022" quat="0.906454 0.000407618 -0.00183044 0.4223" mass="0.66123" diaginertia="0.00543999 0.00404104 0.00313197"/>
                <joint name="head_2_joint" range="-1.0472 0.785398" actuatorfrcrange="-2.77 2.77" damping="0.5" frictionloss="1"/>
                <body name="xtion_link" pos="0.0908 0.08 0" quat="0.707107 -0.707107 0 0">
                  <inertial pos="-0.00936 -3e-05 -0.00273" quat="0.674751 0.674751 -0.211449 0.211449" mass="0.2197" diaginertia="4.3103e-06 4.25556e-06 8.027e-08"/>
                  <body name="xtion_optical_frame" quat="0.5 -0.5 0.5 -0.5">
                    <inertial pos="0 0 0" mass="0.001" diaginertia="1e-05 1e-05 1e-05"/>
                  </body>
                  <body name="xtion_depth_frame" pos="0 0.047 0">
                    <inertial pos="0 0 0" mass="0.001" diaginertia="1e-05 1e-05 1e-05"/>
                    <body name="xtion_depth_optical_frame" quat="0.5 -0.5 0.5 -0.5">
                      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-05 1e-05 1e-05"/>
                    </body>
                  </body>
                  <body name="xtion_rgb_frame" pos="0 0.022 0">
                    <inertial pos="0 0 0" mass="0.001" diaginertia="1e-05 1e-05 1e-05"/>
                    <body name="xtion_rgb_optical_frame" quat="0.5 -0.5 0.5 -0.5">
                      <inertial pos="0 0 0" mass="0.001" diaginertia="1e-05 1e-05 1e-05"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
            <body name="arm_1_link" pos="0.15505 0.014 -0.151" quat="0.707107 0 0 -0.707107">
              <inertial pos="0.063989 0.022546 -0.014608" quat="0.337011 0.745404 0.166715 0.550457" mass="2.08308" diaginertia="0.0105193 0.00853439 0.0019849"/>
              <joint name="arm_1_joint" range="0 2.74889" actuatorfrcrange="-39 39" damping="1" frictionloss="1"/>
              <body name="arm_2_link" pos="0.125 0.0165 -0.031" quat="0.707107 0.707107 0 0">
                <inertial pos="0.035264 0.000327 0.008489" quat="-0.0796011 0.659053 -0.0675193 0.744818" mass="1.7925" diaginertia="0.00483326 0.00470242 0.00163532"/>
                <joint name="arm_2_joint" range="-1.5708 1.09083" actuatorfrcrange="-39 39" damping="1" frictionloss="1"/>
                <body name="arm_3_link" pos="0.0895 0 0.0015" quat="0.5 -0.5 -0.5 0.5">
                  <inertial pos="-0.007956 0.005368 -0.13632" quat="0.515891 -0.0516616 0.000756922 0.855095" mass="2.27586" diaginertia="0.0187167 0.0181835 0.00260385"/>
                  <joint name="arm_3_joint" range="-3.53429 1.5708" actuatorfrcrange="-17.86 17.86" damping="1" frictionloss="1"/>
                  <body name="arm_4_link" pos="-0.02 -0.027 -0.222" quat="0.5 -0.5 -0.5 -0.5">
                    <inertial pos="-0.095658 0.014666 0.018133" quat="0.169972 0.620426 0.207646 0.736929" mass="1.89279" diaginertia="0.0124935 0.0116587 0.0022368"/>
                    <joint name="arm_4_joint" range="-0.392699 2.35619" actuatorfrcrange="-17.86 17.86" damping="1" frictionloss="1"/>
                    <body name="arm_5_link" pos="-0.162 0.02 0.027" quat="0.707107 0 -0.707107 0">
                      <inertial pos="3e-05 -0.00028 0.07831" quat="0.999919 -0.00786688 0.00593161 0.00799836" mass="1.07424" diaginertia="0.0016802 0.00160328 0.000403523"/>
                      <joint name="arm_5_joint" range="-2.0944 2.0944" actuatorfrcrange="-3 3" damping="1" frictionloss="1"/>
                      <body name="arm_6_link" pos="0 0 0.15" quat="0.5 -0.5 -0.5 -0.5">
                        <inertial pos="0.00531 0.00021 2e-05" quat="0 0.707107 0 0.707107" mass="0.28722" diaginertia="0.000126 0.000106 5.9e-05"/>
                        <joint name="arm_6_joint" range="-1.41372 1.41372" actuatorfrcrange="-6.6 6.6" damping="1" frictionloss="1"/>
                        <body name="arm_7_link" quat="0.5 0.5 0.5 0.5">
                          <inertial pos="0.00011 -0.00034 0.02405" mass="0.05935" diaginertia="1.4e-05 1.4e-05 4e-06"/>
                          <joint name="arm_7_joint" range="-2.0944 2.0944" actuatorfrcrange="-6.6 6.6" damping="1" frictionloss="1"/>
                          <body name="arm_tool_link" pos="0 0 0.046" quat="-0.5 0.5 0.5 0.5">
                            <inertial pos="0 0 0" mass="0.1" diaginertia="0 0 0"/>
                            <body name="wrist_ft_link" pos="0.00785 0 0" quat="0.5 0.5 0.5 0.5">
                              <inertial pos="0 0 0" mass="0.1" diaginertia="0 0 0"/>
                              <body name="wrist_ft_tool_link" pos="0 0 0.012725" quat="0.5 -0.5 -0.5 -0.5">
                                <inertial pos="0 0 0" mass="0.1" diaginertia="0 0 0"/>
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
        <body name="torso_fixed_column_link" pos="-0.062 0 0.195">
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-06 1e-06 1e-06"/>
        </body>
      </body>
      <body name="base_cover_link" pos="0 0 0.13">
        <inertial pos="0.22414 2e-05 0.04681" quat="0.000495314 0.706824 -0.000442171 0.707389" mass="0.25821" diaginertia="0.000384971 0.000283351 0.000237192"/>
      </body>
      <body name="rgbd_laser_link" pos="-0.9 0 0">
        <inertial pos="0 0 0" mass="0.0001" diaginertia="0.0001 0.0001 0.0001"/>
      </body>
    </body>
  </worldbody>
</mujoco>
