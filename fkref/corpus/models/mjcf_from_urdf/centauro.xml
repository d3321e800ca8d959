<!-- centauro: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 centauro_description/centauro.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="centauro">
  <compiler angle="radian"/>

  <worldbody>
    <body name="pelvis">
      <inertial pos="-0.00163202 0.0026534 0.0791674" quat="0.0446204 0.715662 0.0168421 0.696817" mass="26.5845" diaginertia="1.06894 1.00056 0.390526"/>
      <body name="imu_link" pos="0.248316 0 0.015"/>
      <body name="torso_2" pos="0.2 0 0.256">
        <inertial pos="-0.0194978 0.00453178 0.137683" quat="0.706114 0.707594 0.0197327 -0.0180129" mass="12.5537" diaginertia="0.06369 0.0473838 0.026802"/>
        <joint name="torso_yaw" range="-2.618 2.618" actuatorfrcrange="-147 147"/>
        <body name="arm1_1" pos="0.0457475 0.169137 0.116626" quat="0.96225 0.084186 -0.0225576 -0.257834">
          <inertial pos="-0.00744572 0.034108 0.000109781" quat="0.461563 0.54214 -0.445839 0.542467" mass="1.96287" diaginertia="0.00689332 0.0054198 0.00332613"/>
          <joint name="j_arm1_1" range="-3.312 1.615" actuatorfrcrange="-147 147" axis="0 1 0"/>
          <body name="arm1_2" pos="-0.09015 0.062 0" quat="0.996195 -0.0871556 0 0">
            <inertial pos="0.0581423 5.74508e-05 -0.0774777" quat="0.716914 -0.118275 -0.124187 0.675739" mass="1.85958" diaginertia="0.0156794 0.0151279 0.00327857"/>
            <joint name="j_arm1_2" range="0.02 3.431" actuatorfrcrange="-147 147" axis="1 0 0"/>
            <body name="arm1_3" pos="0.09015 0 -0.21815">
              <inertial pos="0.0146252 0.000817267 -0.0283335" quat="0.603634 -0.131469 -0.12394 0.776518" mass="1.66781" diaginertia="0.00737031 0.00688019 0.0032086"/>
              <joint name="j_arm1_3" range="-2.552 2.566" actuatorfrcrange="-147 147"/>
              <body name="arm1_4" pos="0.045 0.05515 -0.074">
                <inertial pos="-0.00768331 -0.0403022 -0.0434928" quat="0.983894 -0.157573 0.0796968 0.0277826" mass="1.31573" diaginertia="0.0043973 0.0041202 0.00142636"/>
                <joint name="j_arm1_4" range="-2.465 0.28" actuatorfrcrange="-147 147" axis="0 1 0"/>
                <body name="arm1_5" pos="-0.015 -0.05515 -0.095">
                  <inertial pos="-0.000110796 0.0115908 -0.0781603" quat="0.999411 -0.0326811 -0.00141572 0.0103607" mass="1.49085" diaginertia="0.00856963 0.00776657 0.00272262"/>
                  <joint name="j_arm1_5" range="-2.569 2.562" actuatorfrcrange="-55 55"/>
                  <body name="arm1_6" pos="0 0.049 -0.156">
                    <inertial pos="-4.65024e-06 -0.0380141 -0.0699269" quat="0.993852 -0.0968797 0.00427602 0.0534179" mass="1.12636" diaginertia="0.00519002 0.00494291 0.00113517"/>
                    <joint name="j_arm1_6" range="-1.529 1.509" actuatorfrcrange="-55 55" axis="0 1 0"/>
                    <body name="ball1" pos="0 -0.05 -0.105">
                      <inertial pos="-1.00725e-05 3.75907e-05 0.0197723" quat="0.415061 0.57235 -0.414581 0.572941" mass="1.27" diaginertia="0.00306756 0.0023062 0.00230522"/>
                      <body name="ball1_tip" pos="0 0 -0.07"/>
                      <body name="arm1_8">
                        <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="arm2_1" pos="0.0457475 -0.169137 0.116626" quat="0.96225 -0.084186 -0.0225576 0.257834">
          <inertial pos="-0.00744572 -0.034108 0.000109781" quat="0.54214 0.461563 -0.542467 0.445839" mass="1.96287" diaginertia="0.00689332 0.0054198 0.00332613"/>
          <joint name="j_arm2_1" range="-3.3458 1.6012" actuatorfrcrange="-147 147" axis="0 1 0"/>
          <body name="arm2_2" pos="-0.09015 -0.062 0" quat="0.996195 0.0871556 0 0">
            <inertial pos="0.0581423 -5.74508e-05 -0.0774777" quat="0.675739 -0.124187 -0.118275 0.716914" mass="1.85958" diaginertia="0.0156794 0.0151279 0.00327857"/>
            <joint name="j_arm2_2" range="-3.4258 -0.0138" actuatorfrcrange="-147 147" axis="1 0 0"/>
            <body name="arm2_3" pos="0.09015 0 -0.21815">
              <inertial pos="0.0146252 -0.000817267 -0.0283335" quat="0.776518 -0.12394 -0.131469 0.603634" mass="1.66781" diaginertia="0.00737031 0.00688019 0.0032086"/>
              <joint name="j_arm2_3" range="-2.5614 2.5606" actuatorfrcrange="-147 147"/>
              <body name="arm2_4" pos="0.045 -0.05515 -0.074">
                <inertial pos="-0.00768331 0.0403022 -0.0434928" quat="0.983894 0.157573 0.0796968 -0.0277826" mass="1.31573" diaginertia="0.0043973 0.0041202 0.00142636"/>
                <joint name="j_arm2_4" range="-2.4794 0.2886" actuatorfrcrange="-147 147" axis="0 1 0"/>
                <body name="arm2_5" pos="-0.015 0.05515 -0.095">
                  <inertial pos="-0.000110796 -0.0115908 -0.0781603" quat="0.999411 0.0326811 -0.00141572 -0.0103607" mass="1.49085" diaginertia="0.00856963 0.00776657 0.00272262"/>
                  <joint name="j_arm2_5" range="-2.5394 2.5546" actuatorfrcrange="-55 55"/>
                  <body name="arm2_6" pos="0 -0.049 -0.156">
                    <inertial pos="-4.65024e-06 0.0380141 -0.0699269" quat="0.993852 0.0968797 0.00427602 -0.0534179" mass="1.12636" diaginertia="0.00519002 0.00494291 0.00113517"/>
                    <joint name="j_arm2_6" range="-1.5154 1.5156" actuatorfrcrange="-55 55" axis="0 1 0"/>
                    <body name="ball2" pos="0 0.05 -0.105">
                      <inertial pos="-1.00725e-05 3.75907e-05 0.0197723" quat="0.415061 0.57235 -0.414581 0.572941" mass="1.27" diaginertia="0.00306756 0.0023062 0.00230522"/>
                      <body name="ball2_tip" pos="0 0 -0.07"/>
                      <body name="arm2_8">
                        <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
        <body name="neck_1" pos="0.0030637 0.00616072 0.158">
          <inertial pos="0 0 0" quat="0.528382 0.339064 -0.648462 0.430517" mass="0.338787" diaginertia="0.000508183 0.000407676 0.00014703"/>
          <body name="velodyne_motor" pos="0.0822724 0 0.242">
            <inertial pos="0 0 0" quat="0.528382 0.339064 -0.648462 0.430517" mass="0.338787" diaginertia="0.000508183 0.000407676 0.00014703"/>
            <joint name="velodyne_joint" range="-1.1 1.1" actuatorfrcrange="-35 35" frictionloss="10" axis="0 -1 0"/>
          </body>
          <body name="d435_head_motor" pos="0.06 0 0.1375">
            <inertial pos="0 0 0" quat="0.528382 0.339064 -0.648462 0.430517" mass="0.338787" diaginertia="0.000508183 0.000407676 0.00014703"/>
            <joint name="d435_head_joint" range="-1.1 1.1" actuatorfrcrange="-35 35" frictionloss="10" axis="0 -1 0"/>
            <body name="D435_head_camera_bottom_screw_frame" pos="0.03015 0 -0.0125">
              <body name="D435_head_camera_link" pos="0 0.0175 0.0125">
                <inertial pos="0 0 0" quat="0.707107 0.707107 0 0" mass="0.564" diaginertia="0.00388124 0.00387926 0.00049894"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="D435i_camera_bottom_screw_frame" pos="0.272 0 0.084" quat="0.963771 0 0.266731 0">
        <body name="D435i_camera_link" pos="0.053 0 -0.035" quat="0.999989 9.99996e-06 0.00249998 -0.00399998">
          <inertial pos="0 0 0" quat="0.707107 0.707107 0 0" mass="0.564" diaginertia="0.00388124 0.00387926 0.00049894"/>
        </body>
      </body>
      <body name="hip1_1" pos="0.25 0.125 -0.0566">
        <inertial pos="0.000359586 0.0333388 -0.0591903" quat="0.712917 0.685529 0.104088 -0.104718" mass="2.33492" diaginertia="0.00685516 0.00668482 0.00262008"/>
        <joint name="hip_yaw_1" range="-2.03 2.51" actuatorfrcrange="-304 304" axis="0 0 -1"/>
        <body name="hip2_1" pos="0 0.1146 -0.0625" quat="0.707107 0.707107 0 0">
          <inertial pos="-4.6286e-06 -0.221402 0.0331668" quat="0.756514 0.653967 0.00236921 -0.00285355" mass="3.45721" diaginertia="0.0504699 0.0490878 0.00730749"/>
          <joint name="hip_pitch_1" range="-2.0226 2.02748" actuatorfrcrange="-304 304" axis="0 0 -1"/>
          <body name="knee_1" pos="0 -0.3 0.1182" quat="0 1 0 0">
            <inertial pos="0.000120634 0.146207 0.0297407" quat="0.630451 0.765124 0.101469 -0.0825892" mass="2.11993" diaginertia="0.0184356 0.0182996 0.00425349"/>
            <joint name="knee_pitch_1" range="-2.4056 2.3994" actuatorfrcrange="-304 304" axis="0 0 -1"/>
            <body name="ankle1_1" pos="0 0.2 0.10015" quat="0 1 0 0">
              <inertial pos="0.000123601 -0.0627471 -0.00490685" quat="0.746546 0.647602 -0.0996407 0.115551" mass="1.40234" diaginertia="0.00499928 0.00492895 0.00169743"/>
              <joint name="ankle_pitch_1" range="-2.4056 2.3184" actuatorfrcrange="-147 147" axis="0 0 -1"/>
              <body name="ankle2_1" pos="0 -0.139 -0.00085" quat="0.707107 -0.707107 0 0">
                <inertial pos="0.000185123 0.00173694 -0.0913407" quat="0.999636 0.0269019 0.0011347 0.0014172" mass="2.44093" diaginertia="0.0177116 0.0142815 0.0080567"/>
                <joint name="ankle_yaw_1" range="-2.5626 2.5384" actuatorfrcrange="-35 35" axis="0 0 -1"/>
                <body name="wheel_1" pos="0 0 -0.14435" quat="0.707107 0.707107 0 0">
                  <inertial pos="0 0 0.000154038" quat="0 0.707107 0 0.707107" mass="1.85694" diaginertia="0.0163766 0.00863736 0.00863736"/>
                  <joint name="j_wheel_1" actuatorfrcrange="-35 35" axis="0 0 -1" limited="false"/>
                </body>
                <body name="contact_1" pos="0 0 -0.26835"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="hip1_2" pos="0.25 -0.125 -0.0566">
        <inertial pos="0.000359586 -0.0333388 -0.0591903" quat="0.685529 0.712917 0.104718 -0.104088" mass="2.33492" diaginertia="0.00685516 0.00668482 0.00262008"/>
        <joint name="hip_yaw_2" range="-2.51 2.03" actuatorfrcrange="-304 304" axis="0 0 -1"/>
        <body name="hip2_2" pos="0 -0.1146 -0.0625" quat="0.707107 0.707107 0 0">
          <inertial pos="-4.6286e-06 -0.221402 -0.0331668" quat="0.653967 0.756514 -0.00285355 0.00236921" mass="3.45721" diaginertia="0.0504699 0.0490878 0.00730749"/>
          <joint name="hip_pitch_2" range="-2.0156 2.0354" actuatorfrcrange="-304 304"/>
          <body name="knee_2" pos="0 -0.3 -0.1182" quat="0 1 0 0">
            <inertial pos="0.000120634 0.146207 -0.0297407" quat="0.765124 0.630451 -0.0825892 0.101469" mass="2.11993" diaginertia="0.0184356 0.0182996 0.00425349"/>
            <joint name="knee_pitch_2" range="-2.4006 2.4034" actuatorfrcrange="-304 304"/>
            <body name="ankle1_2" pos="0 0.2 -0.10015" quat="0 1 0 0">
              <inertial pos="0.000123601 -0.0627471 0.00490685" quat="0.647602 0.746546 0.115551 -0.0996407" mass="1.40234" diaginertia="0.00499928 0.00492895 0.00169743"/>
              <joint name="ankle_pitch_2" range="-2.3266 2.3914" actuatorfrcrange="-147 147"/>
              <body name="ankle2_2" pos="0 -0.139 0.00085" quat="0.707107 -0.707107 0 0">
                <inertial pos="0.000185123 -0.00173694 -0.0913407" quat="0.999636 -0.0269019 0.0011347 -0.0014172" mass="2.44093" diaginertia="0.0177116 0.0142815 0.0080567"/>
                <joint name="ankle_yaw_2" range="-2.5546 2.5484" actuatorfrcrange="-35 35" axis="0 0 -1"/>
                <body name="wheel_2" pos="0 0 -0.14435" quat="0.707107 0.707107 0 0">
                  <inertial pos="0 0 -0.000154038" quat="0 0.707107 0 0.707107" mass="1.85694" diaginertia="0.0163766 0.00863736 0.00863736"/>
                  <joint name="j_wheel_2" actuatorfrcrange="-35 35" limited="false"/>
                </body>
                <body name="contact_2" pos="0 0 -0.26835"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="hip1_3" pos="-0.25 0.125 -0.0566">
        <inertial pos="0.000359586 0.0333388 -0.0591903" quat="0.712917 0.685529 0.104088 -0.104718" mass="2.33492" diaginertia="0.00685516 0.00668482 0.00262008"/>
        <joint name="hip_yaw_3" range="-2.51 2.03" actuatorfrcrange="-304 304" axis="0 0 -1"/>
        <body name="hip2_3" pos="0 0.1146 -0.0625" quat="0.707107 0.707107 0 0">
          <inertial pos="-4.6286e-06 -0.221402 0.0331668" quat="0.756514 0.653967 0.00236921 -0.00285355" mass="3.45721" diaginertia="0.0504699 0.0490878 0.00730749"/>
          <joint name="hip_pitch_3" range="-2.0126 2.0384" actuatorfrcrange="-304 304" axis="0 0 -1"/>
          <body name="knee_3" pos="0 -0.3 0.1182" quat="0 1 0 0">
            <inertial pos="0.000120634 0.146207 0.0297407" quat="0.630451 0.765124 0.101469 -0.0825892" mass="2.11993" diaginertia="0.0184356 0.0182996 0.00425349"/>
            <joint name="knee_pitch_3" range="-2.4056 2.4064" actuatorfrcrange="-304 304" axis="0 0 -1"/>
            <body name="ankle1_3" pos="0 0.2 0.10015" quat="0 1 0 0">
              <inertial pos="0.000123601 -0.0627471 -0.00490685" quat="0.746546 0.647602 -0.0996407 0.115551" mass="1.40234" diaginertia="0.00499928 0.00492895 0.00169743"/>
              <joint name="ankle_pitch_3" range="-2.4696 2.4464" actuatorfrcrange="-147 147" axis="0 0 -1"/>
              <body name="ankle2_3" pos="0 -0.139 -0.00085" quat="0.707107 -0.707107 0 0">
                <inertial pos="0.000185123 0.00173694 -0.0913407" quat="0.999636 0.0269019 0.0011347 0.0014172" mass="2.44093" diaginertia="0.0177116 0.0142815 0.0080567"/>
                <joint name="ankle_yaw_3" range="-2.5606 2.5454" actuatorfrcrange="-35 35" axis="0 0 -1"/>
                <body name="wheel_3" pos="0 0 -0.14435" quat="0.707107 0.707107 0 0">
                  <inertial pos="0 0 0.000154038" quat="0 0.707107 0 0.707107" mass="1.85694" diaginertia="0.0163766 0.00863736 0.00863736"/>
                  <joint name="j_wheel_3" actuatorfrcrange="-35 35" axis="0 0 -1" limited="false"/>
                </body>
                <body name="contact_3" pos="0 0 -0.26835"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="hip1_4" pos="-0.25 -0.125 -0.0566">
        <inertial pos="0.000359586 -0.0333388 -0.0591903" quat="0.685529 0.712917 0.104718 -0.104088" mass="2.33492" diaginertia="0.00685516 0.00668482 0.00262008"/>
        <joint name="hip_yaw_4" range="-2.03 2.51" actuatorfrcrange="-304 304" axis="0 0 -1"/>
        <body name="hip2_4" pos="0 -0.1146 -0.0625" quat="0.707107 0.707107 0 0">
          <inertial pos="-4.6286e-06 -0.221402 -0.0331668" quat="0.653967 0.756514 -0.00285355 0.00236921" mass="3.45721" diaginertia="0.0504699 0.0490878 0.00730749"/>
          <joint name="hip_pitch_4" range="-2.0326 2.0524" actuatorfrcrange="-304 304"/>
          <body name="knee_4" pos="0 -0.3 -0.1182" quat="0 1 0 0">
            <inertial pos="0.000120634 0.146207 -0.0297407" quat="0.765124 0.630451 -0.0825892 0.101469" mass="2.11993" diaginertia="0.0184356 0.0182996 0.00425349"/>
            <joint name="knee_pitch_4" range="-2.4176 2.3884" actuatorfrcrange="-304 304"/>
            <body name="ankle1_4" pos="0 0.2 -0.10015" quat="0 1 0 0">
              <inertial pos="0.000123601 -0.0627471 0.00490685" quat="0.647602 0.746546 0.115551 -0.0996407" mass="1.40234" diaginertia="0.00499928 0.00492895 0.00169743"/>
              <joint name="ankle_pitch_4" range="-2.3426 2.3934" actuatorfrcrange="-147 147"/>
              <body name="ankle2_4" pos="0 -0.139 0.00085" quat="0.707107 -0.707107 0 0">
                <inertial pos="0.000185123 -0.00173694 -0.0913407" quat="0.999636 -0.0269019 0.0011347 -0.0014172" mass="2.44093" diaginertia="0.0177116 0.0142815 0.0080567"/>
                <joint name="ankle_yaw_4" range="-2.6046 2.5514" actuatorfrcrange="-35 35" axis="0 0 -1"/>
                <body name="wheel_4" pos="0 0 -0.14435" quat="0.707107 0.707107 0 0">
                  <inertial pos="0 0 -0.000154038" quat="0 0.707107 0 0.707107" mass="1.85694" diaginertia="0.0163766 0.00863736 0.00863736"/>
                  <joint name="j_wheel_4" actuatorfrcrange="-35 35" limited="false"/>
                </body>
                <body name="contact_4" pos="0 0 -0.26835"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
