<!-- Exercises: a <transmission> naming a joint the model does not have (as in reduced
     models cut from a full robot): transmissions are not kinematics, so FK is unaffected. -->
<robot name="roboticstoolbox_transmission_unknown_joint">
  <link name="base"/>
  <link name="arm"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <transmission name="removed_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="removed_joint">
      <hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface>
    </joint>
    <actuator name="removed_motor">
      <mechanicalReduction>1.0</mechanicalReduction>
    </actuator>
  </transmission>
</robot>
