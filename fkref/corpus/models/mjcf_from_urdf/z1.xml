<!-- z1: MuJoCo 4.0.1's conversion of example-robot-data 6.0.0 z1_description/z1.urdf (python -m fkref.corpus.mjcf_conversion) -->
<mujoco model="z1_description">
  <compiler angle="radian"/>

  <worldbody>
    <body name="link00">
      <inertial pos="-0.00334984 -0.00013615 0.0249584" quat="-0.00692206 0.682592 0.00133282 0.730766" mass="0.472475" diaginertia="0.000531375 0.000415207 0.000378658"/>
      <body name="link01" pos="0 0 0.0585">
        <inertial pos="2.47e-06 -0.00025198 0.0231717" quat="0.708578 0.705633 0.000281462 -0.000355928" mass="0.673326" diaginertia="0.00128328 0.000839362 0.000719308"/>
        <joint name="joint1" range="-2.61799 2.61799" actuatorfrcrange="-30 30" damping="1" frictionloss="1"/>
        <body name="link02" pos="0 0 0.045">
          <inertial pos="-0.110126 0.00240029 0.00158266" quat="0.00748059 0.707092 -0.0114473 0.70699" mass="1.19132" diaginertia="0.0246612 0.0243113 0.00100468"/>
          <joint name="joint2" range="0 2.96706" actuatorfrcrange="-60 60" damping="2" frictionloss="2" axis="0 1 0"/>
          <body name="link03" pos="-0.35 0 0">
            <inertial pos="0.106092 -0.00541815 0.0347638" quat="0.540557 0.443576 0.426318 0.573839" mass="0.839409" diaginertia="0.00954365 0.00938711 0.000558432"/>
            <joint name="joint3" range="-2.87979 0" actuatorfrcrange="-30 30" damping="1" frictionloss="1" axis="0 1 0"/>
            <body name="link04" pos="0.218 0 0.057">
              <inertial pos="0.0436668 0.00364738 -0.00170192" quat="0.0390835 0.726445 -0.0526787 0.684087" mass="0.564046" diaginertia="0.000981656 0.00094053 0.000302655"/>
              <joint name="joint4" range="-1.51844 1.51844" actuatorfrcrange="-30 30" damping="1" frictionloss="1" axis="0 1 0"/>
              <body name="link05" pos="0.07 0 0">
                <inertial pos="0.0312153 0 0.00646316" quat="0.462205 0.535209 0.537851 0.45895" mass="0.389385" diaginertia="0.000558961 0.000547317 0.000167332"/>
                <joint name="joint5" range="-1.3439 1.3439" actuatorfrcrange="-30 30" damping="1" frictionloss="1"/>
                <body name="link06" pos="0.0492 0 0">
                  <inertial pos="0.0241569 -0.00017355 -0.00143876" quat="0.998779 0.0457735 -0.00663717 0.0173548" mass="0.288758" diaginertia="0.00018333 0.000147464 0.000146786"/>
                  <joint name="joint6" range="-2.79253 2.79253" actuatorfrcrange="-30 30" damping="1" frictionloss="1" axis="1 0 0"/>
                  <body name="gripperStator" pos="0.051 0 0">
                    <inertial pos="0.0476443 -0.00035819 -0.00249162" quat="0.361646 0.6319 0.475432 0.493842" mass="0.526037" diaginertia="0.000686526 0.000682432 0.000366943"/>
                    <body name="gripperMover" pos="0.049 0 0">
                      <inertial pos="0.0132063 0.00476708 0.00380534" quat="0.0631093 0.669067 -0.0615783 0.737953" mass="0.276213" diaginertia="0.000359044 0.000270888 0.000172378"/>
                      <joint name="jointGripper" range="-1.5707 0" actuatorfrcrange="-30 30" damping="1" frictionloss="1" axis="0 1 0"/>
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
