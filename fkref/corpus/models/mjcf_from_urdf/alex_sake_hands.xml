<!-- alex_sake_hands: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 alex_description/alex_sake_hands.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="alex_sake_hands">
  <compiler angle="radian"/>

  <worldbody>
    <body name="Pelvis">
      <inertial pos="-0.010295 -0.001599 0.056458" quat="-0.0727555 0.63825 -0.0421795 0.765222" mass="4.074" diaginertia="0.0162229 0.0153787 0.0100126"/>
      <body name="SpineYawLink" pos="0 0 0.1045">
        <inertial pos="0.00785 0.001802 0.030654" quat="0.0288782 0.510612 -0.0418073 0.858308" mass="1.839" diaginertia="0.00760719 0.00716211 0.00478968"/>
        <joint name="SpineYaw" range="-1.0472 1.0472" actuatorfrcrange="-150 150" damping="0.05"/>
        <body name="SpineRollLink" pos="-0.015 0 0.0528">
          <inertial pos="0.000674 0.000626 0.018996" quat="0.545543 0.575926 -0.440254 0.420557" mass="0.235" diaginertia="0.000195897 0.000187653 0.000148029"/>
          <joint name="SpineRoll" range="-0.436332 0.436332" actuatorfrcrange="-150 150" damping="0.05" axis="1 0 0"/>
          <body name="Torso" pos="0 0 0.035">
            <inertial pos="0.003673 5.9e-05 0.160289" quat="0.999491 0.0315053 -0.00495737 -0.000282348" mass="17.574" diaginertia="0.247262 0.158701 0.153458"/>
            <joint name="SpinePitch" range="-0.523599 0.785398" actuatorfrcrange="-250 250" damping="0.05" axis="0 1 0"/>
            <body name="TorsoLeftIMULink" pos="0.0797849 0.109323 0.176237" quat="0.298836 0.640856 0.298836 0.640856">
              <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
            </body>
            <body name="TorsoRightIMULink" pos="0.0797849 -0.0905568 0.160486" quat="0.640856 0.298836 0.640856 0.298836">
              <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
            </body>
            <body name="NeckYawLink" pos="0 0 0.307953">
              <inertial pos="0.007143 0.006943 0.109823" quat="0.993302 -0.03968 0.0538483 -0.0942221" mass="1.141" diaginertia="0.0075667 0.00743314 0.00097633"/>
              <joint name="NeckYaw" range="-1.5708 1.5708" actuatorfrcrange="-20 20" damping="0.05"/>
              <body name="Head" pos="0.025 0.01 0.207252">
                <inertial pos="0.03237 -0.013568 0.007163" quat="0.356443 0.417343 0.810915 0.202952" mass="1.677" diaginertia="0.00829879 0.00795064 0.00440792"/>
                <joint name="NeckPitch" range="-1.0472 1.0472" actuatorfrcrange="-20 20" damping="0.05" axis="0 1 0"/>
              </body>
            </body>
            <body name="TorsoIMULink" pos="0.00399725 -0.0122502 0.24512" quat="0.707107 0 0 -0.707107">
              <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
            </body>
            <body name="LeftShoulderPitchLink" pos="0 0.12799 0.235694" quat="0.939693 0.34202 0 0">
              <inertial pos="-0.00264 0.12135 -0.006824" quat="0.517001 0.472983 -0.455674 0.548962" mass="2.99" diaginertia="0.0118895 0.0111185 0.00502657"/>
              <joint name="LeftShoulderPitch" range="-3.14159 1.22173" actuatorfrcrange="-150 150" damping="0.05" axis="0 1 0"/>
              <body name="LeftShoulderRollLink" pos="0 0.15676 -0.013" quat="0.939693 -0.34202 0 0">
                <inertial pos="0.0125171 0.0188309 -0.0384985" quat="0.973134 0.207966 0.0985091 0.00749518" mass="0.972" diaginertia="0.0030207 0.00259642 0.00112668"/>
                <joint name="LeftShoulderRoll" range="-0.349066 2.79253" actuatorfrcrange="-150 150" damping="0.05" axis="1 0 0"/>
                <body name="LeftShoulderYawLink" pos="0 0.035 0">
                  <inertial pos="0.00510403 0.00314332 -0.216954" quat="0.998992 0.00841454 -0.0337398 0.0283941" mass="2.91" diaginertia="0.0268913 0.0265586 0.00293635"/>
                  <joint name="LeftShoulderYaw" range="-1.91986 1.22173" actuatorfrcrange="-80 80" damping="0.05"/>
                  <body name="LeftElbowPitchLink" pos="0.015 0 -0.3127">
                    <inertial pos="-0.0118032 -0.0035763 -0.0494675" quat="0.39772 0.136427 -0.223874 0.879254" mass="0.45" diaginertia="0.000763771 0.0007185 0.000400329"/>
                    <joint name="LeftElbowPitch" range="-2.35619 0.174533" actuatorfrcrange="-80 80" damping="0.05" axis="0 1 0"/>
                    <body name="LeftWristYawLink" pos="-0.015 0 0">
                      <inertial pos="-0.00263832 -0.00050534 -0.130184" quat="0.727802 -0.00941937 0.0163148 0.685528" mass="1.547" diaginertia="0.00407537 0.00378614 0.00151669"/>
                      <joint name="LeftWristYaw" range="-2.61799 2.61799" actuatorfrcrange="-20 20" damping="0.05"/>
                      <body name="LeftWristRollLink" pos="0 -0.013 -0.25">
                        <inertial pos="4.053e-05 0.0103839 0.00035532" quat="-0.103179 0.604834 0.16869 0.77141" mass="0.909" diaginertia="0.000516439 0.000493431 0.000471331"/>
                        <joint name="LeftWristRoll" range="-1.8326 0.610865" actuatorfrcrange="-20 20" damping="0.05" axis="1 0 0"/>
                        <body name="LeftGripperYawLink" pos="0 0.013 -0.031">
                          <inertial pos="-0.000217 -0.000349 0.009761" quat="0.512869 0.0408395 0.0209889 0.857238" mass="0.251" diaginertia="7.55767e-05 7.16659e-05 3.20575e-05"/>
                          <joint name="LeftGripperYaw" range="-2.61799 2.61799" actuatorfrcrange="-20 20" damping="0.05"/>
                          <body name="LeftSakePalmLink" pos="0 0 -0.021">
                            <inertial pos="0.01 0 -0.06" mass="0.3" diaginertia="0.0005 0.0003 0.0003"/>
                            <body name="LeftSakeBaseFingerLink1" pos="0 0.0299 -0.0754" quat="0.992198 -0.124675 0 0">
                              <inertial pos="0 0 0" mass="0.05" diaginertia="0.0001 0.0001 0.0001"/>
                              <joint name="Left_GRIPPER_X1" range="-0.06 1.9" actuatorfrcrange="-1 1" damping="0.05" axis="1 0 0"/>
                              <body name="LeftSakeFingerTip1" pos="0 0 -0.052">
                                <inertial pos="0 0 0" mass="0.05" diaginertia="0.0001 0.0001 0.0001"/>
                              </body>
                            </body>
                            <body name="LeftSakeBaseFingerLink2" pos="0 -0.0299 -0.0754" quat="0.992198 0.124675 0 0">
                              <inertial pos="0 0 0" mass="0.05" diaginertia="0.0001 0.0001 0.0001"/>
                              <joint name="Left_GRIPPER_X2" range="-0.06 1.9" actuatorfrcrange="-1 1" damping="0.05" axis="-1 0 0"/>
                              <body name="LeftSakeFingerTip2" pos="0 0 -0.052">
                                <inertial pos="0 0 0" mass="0.05" diaginertia="0.0001 0.0001 0.0001"/>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                      <body name="LeftWristYawIMULink" pos="-0.048986 0.011658 -0.149476" quat="0.499898 0.5 0.500102 0.5">
                        <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                      </body>
                    </body>
                  </body>
                  <body name="LeftShoulderYawIMULink" pos="-0.00633723 -0.00669505 -0.198815" quat="-0.110616 0.110616 0.698401 -0.698401">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                </body>
              </body>
              <body name="LeftShoulderPitchIMULink" pos="0.0143262 0.0755071 -0.00245783" quat="2.31079e-07 -0.707107 0.707107 -2.31079e-07">
                <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
              </body>
            </body>
            <body name="RightShoulderPitchLink" pos="0 -0.12799 0.235694" quat="0.939693 -0.34202 0 0">
              <inertial pos="-0.00264 -0.12135 -0.006824" quat="0.473009 0.514548 -0.55048 0.456591" mass="2.99" diaginertia="0.0118186 0.0110548 0.00496824"/>
              <joint name="RightShoulderPitch" range="-3.14159 1.22173" actuatorfrcrange="-1000 1000" damping="0.05" axis="0 1 0"/>
              <body name="RightShoulderRollLink" pos="0 -0.15676 -0.013" quat="0.939693 0.34202 0 0">
                <inertial pos="0.012489 -0.01882 -0.0385" quat="0.973253 -0.207106 0.0993731 -0.00335638" mass="0.972" diaginertia="0.00302136 0.00259726 0.00112838"/>
                <joint name="RightShoulderRoll" range="-2.79253 0.349066" actuatorfrcrange="-1000 1000" damping="0.05" axis="1 0 0"/>
                <body name="RightShoulderYawLink" pos="0 -0.035 0">
                  <inertial pos="0.00524 -0.00274 -0.21745" quat="0.999191 -0.0102886 -9.17433e-05 0.0388851" mass="2.91" diaginertia="0.0248715 0.0246048 0.00297914"/>
                  <joint name="RightShoulderYaw" range="-1.22173 1.91986" actuatorfrcrange="-1000 1000" damping="0.05"/>
                  <body name="RightElbowPitchLink" pos="0.015 0 -0.3127">
                    <inertial pos="-0.0127 0.006913 -0.048421" quat="0.767453 -0.123936 0.169719 0.605683" mass="0.45" diaginertia="0.000681437 0.000646915 0.000333448"/>
                    <joint name="RightElbowPitch" range="-2.35619 0.174533" actuatorfrcrange="-1000 1000" damping="0.05" axis="0 1 0"/>
                    <body name="RightWristYawLink" pos="-0.015 0 0">
                      <inertial pos="-0.002616 0.000462 -0.13019" quat="0.683756 0.0159437 -0.00915836 0.729479" mass="1.547" diaginertia="0.00406827 0.00377956 0.00151166"/>
                      <joint name="RightWristYaw" range="-2.61799 2.61799" actuatorfrcrange="-20 20" damping="0.05"/>
                      <body name="RightWristRollLink" pos="0 0.013 -0.25">
                        <inertial pos="-4.81e-05 -0.012143 0.000196" quat="0.0878564 0.518819 -0.194787 0.827748" mass="0.909" diaginertia="0.000600765 0.000559304 0.000538631"/>
                        <joint name="RightWristRoll" range="-0.610865 1.8326" actuatorfrcrange="-20 20" damping="0.05" axis="1 0 0"/>
                        <body name="RightGripperYawLink" pos="0 -0.013 -0.031">
                          <inertial pos="-0.000217 -0.000349 0.009761" quat="0.512869 0.0408395 0.0209889 0.857238" mass="0.251" diaginertia="7.55767e-05 7.16659e-05 3.20575e-05"/>
                          <joint name="RightGripperYaw" range="-2.61799 2.61799" actuatorfrcrange="-20 20" damping="0.05"/>
                          <body name="RightSakePalmLink" pos="0 0 -0.021">
                            <inertial pos="0.01 0 -0.06" mass="0.3" diaginertia="0.0005 0.0003 0.0003"/>
                            <body name="RightSakeBaseFingerLink1" pos="0 0.0299 -0.0754" quat="0.992198 -0.124675 0 0">
                              <inertial pos="0 0 0" mass="0.05" diaginertia="0.0001 0.0001 0.0001"/>
                              <joint name="Right_GRIPPER_X1" range="-0.06 1.9" actuatorfrcrange="-1 1" damping="0.05" axis="1 0 0"/>
                              <body name="RightSakeFingerTip1" pos="0 0 -0.052">
                                <inertial pos="0 0 0" mass="0.05" diaginertia="0.0001 0.0001 0.0001"/>
                              </body>
                            </body>
                            <body name="RightSakeBaseFingerLink2" pos="0 -0.0299 -0.0754" quat="0.992198 0.124675 0 0">
                              <inertial pos="0 0 0" mass="0.05" diaginertia="0.0001 0.0001 0.0001"/>
                              <joint name="Right_GRIPPER_X2" range="-0.06 1.9" actuatorfrcrange="-1 1" damping="0.05" axis="-1 0 0"/>
                              <body name="RightSakeFingerTip2" pos="0 0 -0.052">
                                <inertial pos="0 0 0" mass="0.05" diaginertia="0.0001 0.0001 0.0001"/>
                              </body>
                            </body>
                          </body>
                        </body>
                      </body>
                      <body name="RightWristYawIMULink" pos="-0.048986 0.011658 -0.149476" quat="0.499898 0.5 0.500102 0.5">
                        <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                      </body>
                    </body>
                  </body>
                  <body name="RightShoulderYawIMULink" pos="0.00119168 0.00914134 -0.198815" quat="0.698401 -0.698401 -0.110616 0.110616">
                    <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
                  </body>
                </body>
              </body>
              <body name="RightShoulderPitchIMULink" pos="0.0143262 -0.100013 -0.00245783" quat="2.31079e-07 0.707107 -0.707107 -2.31079e-07">
                <inertial pos="0 0 0" mass="0" diaginertia="0 0 0"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
