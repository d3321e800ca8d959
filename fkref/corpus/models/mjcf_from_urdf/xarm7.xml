<!-- xarm7: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 xarm_description/xarm7.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="UF_ROBOT">
  <compiler angle="radian"/>

  <worldbody>
    <body name="link_base">
      <inertial pos="-0.021131 -0.0016302 0.056488" quat="0.696843 0.20176 0.10388 0.680376" mass="0.88556" diaginertia="0.00382023 0.00335282 0.00167725"/>
      <body name="link1" pos="0 0 0.267">
        <inertial pos="-0.0002 0.02905 -0.01233" quat="0.978953 -0.202769 -0.00441616 -0.0227264" mass="2.382" diaginertia="0.00569127 0.00533384 0.00293865"/>
        <joint name="joint1" range="-6.28319 6.28319" actuatorfrcrange="-50 50" damping="10" frictionloss="1"/>
        <body name="link2" quat="0.707105 -0.707108 0 0">
          <inertial pos="0.00022 -0.12856 0.01735" quat="0.50198 0.86483 -0.00778841 0.00483285" mass="1.869" diaginertia="0.00959898 0.00937717 0.00201315"/>
          <joint name="joint2" range="-2.059 2.0944" actuatorfrcrange="-50 50" damping="10" frictionloss="1"/>
          <body name="link3" pos="0 -0.293 0" quat="0.707105 0.707108 0 0">
            <inertial pos="0.0466 -0.02463 -0.00768" quat="0.913819 0.289775 0.281481 -0.0416456" mass="1.6383" diaginertia="0.00351721 0.00294089 0.00195868"/>
            <joint name="joint3" range="-6.28319 6.28319" actuatorfrcrange="-30 30" damping="5" frictionloss="1"/>
            <body name="link4" pos="0.0525 0 0" quat="0.707105 0.707108 0 0">
              <inertial pos="0.07047 -0.11575 0.012" quat="0.422108 0.852026 -0.126025 0.282832" mass="1.7269" diaginertia="0.00657137 0.00647948 0.00186763"/>
              <joint name="joint4" range="-0.19198 3.927" actuatorfrcrange="-30 30" damping="5" frictionloss="1"/>
              <body name="link5" pos="0.0775 -0.3425 0" quat="0.707105 0.707108 0 0">
                <inertial pos="-0.00032 0.01604 -0.026" quat="0.999311 -0.0304457 0.000577067 0.0212082" mass="1.3203" diaginertia="0.00534729 0.00499076 0.0013489"/>
                <joint name="joint5" range="-6.28319 6.28319" actuatorfrcrange="-30 30" damping="5" frictionloss="1"/>
                <body name="link6" quat="0.707105 0.707108 0 0">
                  <inertial pos="0.06469 0.03278 0.02141" quat="-0.217672 0.772419 0.16258 0.574069" mass="1.325" diaginertia="0.00245421 0.00221646 0.00107273"/>
                  <joint name="joint6" range="-1.69297 3.14159" actuatorfrcrange="-20 20" damping="2" frictionloss="1"/>
                  <body name="link7" pos="0.076 0.097 0" quat="0.707105 -0.707108 0 0">
                    <inertial pos="0 -0.00677 -0.01098" quat="0.487612 0.512088 -0.512088 0.487612" mass="0.17" diaginertia="0.000132176 9.3e-05 5.85236e-05"/>
                    <joint name="joint7" range="-6.28319 6.28319" actuatorfrcrange="-20 20" damping="2" frictionloss="1"/>
                    <body name="link_eef"/>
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
