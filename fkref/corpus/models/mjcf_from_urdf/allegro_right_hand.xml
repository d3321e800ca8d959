<!-- allegro_right_hand: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 allegro_hand_description/allegro_right_hand.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="allegro_hand_right">
  <compiler angle="radian"/>

  <worldbody>
    <body name="palm_link">
      <inertial pos="0 0 0.0475" mass="0.4154" diaginertia="0.0001 0.0001 0.0001"/>
      <body name="link_0.0" pos="0 0.0435 -0.001542" quat="0.999048 -0.0436194 0 0">
        <inertial pos="0 0 0" quat="0.707107 0.707107 0 0" mass="0.0119" diaginertia="1.01667e-06 1.01667e-06 6.47677e-07"/>
        <joint name="joint_0.0" range="-0.47 0.47" actuatorfrcrange="-15 15" damping="3" frictionloss="10"/>
        <body name="link_1.0" pos="0 0 0.0164">
          <inertial pos="0 0 0" quat="0.702596 0.559386 -0.178354 0.402039" mass="0.065" diaginertia="9.45538e-05 7.63254e-05 1.82284e-05"/>
          <joint name="joint_1.0" range="-0.196 1.61" actuatorfrcrange="-15 15" damping="3" frictionloss="5" axis="0 1 0"/>
          <body name="link_2.0" pos="0 0 0.054">
            <inertial pos="0 0 0" quat="0.719796 0.528175 -0.157463 0.422054" mass="0.0355" diaginertia="3.43546e-05 2.41977e-05 1.01569e-05"/>
            <joint name="joint_2.0" range="-0.174 1.709" actuatorfrcrange="-15 15" damping="8" frictionloss="10" axis="0 1 0"/>
            <body name="link_3.0" pos="0 0 0.0384">
              <inertial pos="0 0 0" quat="0.760448 0.456478 -0.161223 0.432844" mass="0.0096" diaginertia="4.3506e-06 4.3506e-06 4.3506e-06"/>
              <joint name="joint_3.0" range="-0.227 1.618" actuatorfrcrange="-15 15" damping="10" frictionloss="12" axis="0 1 0"/>
              <body name="link_3.0_tip" pos="0 0 0.0267">
                <inertial pos="0 0 0" mass="0.0168" diaginertia="9.68e-07 9.68e-07 9.68e-07"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="link_4.0" pos="0 0 0.0007">
        <inertial pos="0 0 0" quat="0.707107 0.707107 0 0" mass="0.0119" diaginertia="1.01667e-06 1.01667e-06 6.47677e-07"/>
        <joint name="joint_4.0" range="-0.47 0.47" actuatorfrcrange="-15 15" damping="3" frictionloss="10"/>
        <body name="link_5.0" pos="0 0 0.0164">
          <inertial pos="0 0 0" quat="0.702596 0.559386 -0.178354 0.402039" mass="0.065" diaginertia="9.45538e-05 7.63254e-05 1.82284e-05"/>
          <joint name="joint_5.0" range="-0.196 1.61" actuatorfrcrange="-15 15" damping="3" frictionloss="5" axis="0 1 0"/>
          <body name="link_6.0" pos="0 0 0.054">
            <inertial pos="0 0 0" quat="0.719796 0.528175 -0.157463 0.422054" mass="0.0355" diaginertia="3.43546e-05 2.41977e-05 1.01569e-05"/>
            <joint name="joint_6.0" range="-0.174 1.709" actuatorfrcrange="-15 15" damping="8" frictionloss="10" axis="0 1 0"/>
            <body name="link_7.0" pos="0 0 0.0384">
              <inertial pos="0 0 0" quat="0.760448 0.456478 -0.161223 0.432844" mass="0.0096" diaginertia="4.3506e-06 4.3506e-06 4.3506e-06"/>
              <joint name="joint_7.0" range="-0.227 1.618" actuatorfrcrange="-15 15" damping="10" frictionloss="12" axis="0 1 0"/>
              <body name="link_7.0_tip" pos="0 0 0.0267">
                <inertial pos="0 0 0" mass="0.0168" diaginertia="9.68e-07 9.68e-07 9.68e-07"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="link_8.0" pos="0 -0.0435 -0.001542" quat="0.999048 0.0436194 0 0">
        <inertial pos="0 0 0" quat="0.707107 0.707107 0 0" mass="0.0119" diaginertia="1.01667e-06 1.01667e-06 6.47677e-07"/>
        <joint name="joint_8.0" range="-0.47 0.47" actuatorfrcrange="-15 15" damping="3" frictionloss="10"/>
        <body name="link_9.0" pos="0 0 0.0164">
          <inertial pos="0 0 0" quat="0.702596 0.559386 -0.178354 0.402039" mass="0.065" diaginertia="9.45538e-05 7.63254e-05 1.82284e-05"/>
          <joint name="joint_9.0" range="-0.196 1.61" actuatorfrcrange="-15 15" damping="3" frictionloss="5" axis="0 1 0"/>
          <body name="link_10.0" pos="0 0 0.054">
            <inertial pos="0 0 0" quat="0.719796 0.528175 -0.157463 0.422054" mass="0.0355" diaginertia="3.43546e-05 2.41977e-05 1.01569e-05"/>
            <joint name="joint_10.0" range="-0.174 1.709" actuatorfrcrange="-15 15" damping="8" frictionloss="10" axis="0 1 0"/>
            <body name="link_11.0" pos="0 0 0.0384">
              <inertial pos="0 0 0" quat="0.760448 0.456478 -0.161223 0.432844" mass="0.0096" diaginertia="4.3506e-06 4.3506e-06 4.3506e-06"/>
              <joint name="joint_11.0" range="-0.227 1.618" actuatorfrcrange="-15 15" damping="10" frictionloss="12" axis="0 1 0"/>
              <body name="link_11.0_tip" pos="0 0 0.0267">
                <inertial pos="0 0 0" mass="0.0168" diaginertia="9.68e-07 9.68e-07 9.68e-07"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="link_12.0" pos="-0.0182 0.019333 -0.045987" quat="0.477714 -0.521334 -0.521334 -0.477714">
        <inertial pos="0 0 0" quat="0.692635 0.569362 -0.0714301 0.437013" mass="0.0176" diaginertia="2.75062e-05 1.64363e-05 1.10699e-05"/>
        <joint name="joint_12.0" range="0.263 1.396" actuatorfrcrange="-15 15" damping="3" frictionloss="10" axis="-1 0 0"/>
        <body name="link_13.0" pos="-0.027 0.005 0.0399">
          <inertial pos="0 0 0" quat="0.880876 0.0269589 -0.334292 0.334036" mass="0.0119" diaginertia="6.69136e-06 3.76201e-06 2.92935e-06"/>
          <joint name="joint_13.0" range="-0.105 1.163" actuatorfrcrange="-15 15" damping="3" frictionloss="5"/>
          <body name="link_14.0" pos="0 0 0.0177">
            <inertial pos="0 0 0" quat="0.70472 0.55555 -0.174904 0.405146" mass="0.038" diaginertia="5.17751e-05 4.10897e-05 1.06853e-05"/>
            <joint name="joint_14.0" range="-0.189 1.644" actuatorfrcrange="-15 15" damping="3" frictionloss="10" axis="0 1 0"/>
            <body name="link_15.0" pos="0 0 0.0514">
              <inertial pos="0 0 0" quat="0.714142 0.538398 -0.162448 0.416821" mass="0.0388" diaginertia="2.68646e-05 2.68646e-05 2.68646e-05"/>
              <joint name="joint_15.0" range="-0.162 1.719" actuatorfrcrange="-15 15" damping="3" frictionloss="12" axis="0 1 0"/>
              <body name="link_15.0_tip" pos="0 0 0.0423">
                <inertial pos="0 0 0" mass="0.0168" diaginertia="9.68e-07 9.68e-07 9.68e-07"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
