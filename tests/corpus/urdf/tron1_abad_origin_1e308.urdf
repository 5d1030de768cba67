<?xml version="1.0"?>
<!-- pedipulation's own Tron1 wheel-foot (WF_TRON1A) model, written by
     models/tron1/generate_models.py from the facts of docs/tron1.md:
     joints sec. 1.1, inertials sec. 2, collision primitives sec. 3 (URDF column),
     limits sec. 4. No meshes, no visuals. Provenance: models/tron1/README.md. -->
<robot name="wheel_biped">
  <link name="base_Link">
    <inertial>
      <origin xyz="0.04576 0.00014 -0.16398" rpy="0 0 0"/>
      <mass value="9.585"/>
      <inertia ixx="0.140110479" ixy="0.000534939" ixz="0.028184116" iyy="0.110641449" iyz="-2.7278e-05" izz="0.098944542"/>
    </inertial>
    <collision>
      <origin xyz="0.03 0 -0.072" rpy="0 0 0"/>
      <geometry><box size="0.27 0.26 0.19"/></geometry>
    </collision>
  </link>
  <link name="limx_imu">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="1e-06" iyz="0" izz="1e-06"/>
    </inertial>
  </link>
  <joint name="limx_imu_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="base_Link"/>
    <child link="limx_imu"/>
  </joint>
  <!-- leg L: y offsets, Ixy, Iyz mirrored; hip/knee axes and limits mirrored (docs/tron1.md sec. 1.1 mirror rule) -->
  <link name="abad_L_Link">
    <inertial>
      <origin xyz="-0.06977 0.04479 0.00057" rpy="0 0 0"/>
      <mass value="1.469"/>
      <inertia ixx="0.001555384" ixy="0.00039778" ixz="-1.31e-05" iyy="0.00235925" iyz="-9.8e-07" izz="0.00208092"/>
    </inertial>
    <collision>
      <origin xyz="0.03 0 0" rpy="1.57 0 1.57"/>
      <geometry><cylinder radius="0.05" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="abad_L_Joint" type="revolute">
    <origin xyz="1e308 0.105 -0.2602" rpy="0 0 0"/>
    <parent link="base_Link"/>
    <child link="abad_L_Link"/>
    <axis xyz="1.0 0 0"/>
    <limit lower="-0.38397" upper="1.39626" effort="80" velocity="15"/>
  </joint>
  <link name="hip_L_Link">
    <inertial>
      <origin xyz="-0.02869 -0.0477 -0.03992" rpy="0 0 0"/>
      <mass value="2.3"/>
      <inertia ixx="0.01693728" ixy="0.00164703" ixz="-0.00923253" iyy="0.02285328" iyz="0.0022024" izz="0.00933419"/>
    </inertial>
    <collision>
      <origin xyz="-0.1 -0.03 -0.14" rpy="0 0.53 0"/>
      <geometry><cylinder radius="0.035" length="0.15"/></geometry>
    </collision>
  </link>
  <joint name="hip_L_Joint" type="revolute">
    <origin xyz="-0.077 0.0205 0" rpy="0 0 0"/>
    <parent link="abad_L_Link"/>
    <child link="hip_L_Link"/>
    <axis xyz="0 1.0 0"/>
    <limit lower="-1.012291" upper="1.396263" effort="80" velocity="15"/>
  </joint>
  <link name="knee_L_Link">
    <inertial>
      <origin xyz="0.11913 0.01106 -0.20363" rpy="0 0 0"/>
      <mass value="1.49"/>
      <inertia ixx="0.0132328" ixy="-0.00043546" ixz="0.00693569" iyy="0.01766137" iyz="0.00079087" izz="0.00501698"/>
    </inertial>
    <collision>
      <origin xyz="0.078 0 -0.12" rpy="0 -0.55 0"/>
      <geometry><cylinder radius="0.015" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="knee_L_Joint" type="revolute">
    <origin xyz="-0.15 -0.0205 -0.25981" rpy="0 0 0"/>
    <parent link="hip_L_Link"/>
    <child link="knee_L_Link"/>
    <axis xyz="0 -1.0 0"/>
    <limit lower="-0.872665" upper="1.361357" effort="80" velocity="15"/>
  </joint>
  <link name="wheel_L_Link">
    <inertial>
      <origin xyz="3e-05 0.00807 -2e-05" rpy="0 0 0"/>
      <mass value="1.08"/>
      <inertia ixx="0.00515512" ixy="1e-08" ixz="-9.7e-07" iyy="0.00974272" iyz="-1e-08" izz="0.005154"/>
    </inertial>
    <collision>
      <origin xyz="0 0.00707 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.127" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="wheel_L_Joint" type="continuous">
    <origin xyz="0.15 0.0435 -0.25981" rpy="0 0 0"/>
    <parent link="knee_L_Link"/>
    <child link="wheel_L_Link"/>
    <axis xyz="0 1.0 0"/>
    <limit effort="40" velocity="40"/>
    <dynamics damping="0" friction="0.01"/>
  </joint>
  <!-- leg R: y offsets, Ixy, Iyz mirrored; hip/knee axes and limits mirrored (docs/tron1.md sec. 1.1 mirror rule) -->
  <link name="abad_R_Link">
    <inertial>
      <origin xyz="-0.06977 -0.04479 0.00057" rpy="0 0 0"/>
      <mass value="1.469"/>
      <inertia ixx="0.001555384" ixy="-0.00039778" ixz="-1.31e-05" iyy="0.00235925" iyz="9.8e-07" izz="0.00208092"/>
    </inertial>
    <collision>
      <origin xyz="0.03 0 0" rpy="1.57 0 1.57"/>
      <geometry><cylinder radius="0.05" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="abad_R_Joint" type="revolute">
    <origin xyz="0.05556 -0.105 -0.2602" rpy="0 0 0"/>
    <parent link="base_Link"/>
    <child link="abad_R_Link"/>
    <axis xyz="1.0 0 0"/>
    <limit lower="-1.39626" upper="0.38397" effort="80" velocity="15"/>
  </joint>
  <link name="hip_R_Link">
    <inertial>
      <origin xyz="-0.02869 0.0477 -0.03992" rpy="0 0 0"/>
      <mass value="2.3"/>
      <inertia ixx="0.01693728" ixy="-0.00164703" ixz="-0.00923253" iyy="0.02285328" iyz="-0.0022024" izz="0.00933419"/>
    </inertial>
    <collision>
      <origin xyz="-0.1 0.03 -0.14" rpy="0 0.53 0"/>
      <geometry><cylinder radius="0.035" length="0.15"/></geometry>
    </collision>
  </link>
  <joint name="hip_R_Joint" type="revolute">
    <origin xyz="-0.077 -0.0205 0" rpy="0 0 0"/>
    <parent link="abad_R_Link"/>
    <child link="hip_R_Link"/>
    <axis xyz="0 -1.0 0"/>
    <limit lower="-1.396263" upper="1.012291" effort="80" velocity="15"/>
  </joint>
  <link name="knee_R_Link">
    <inertial>
      <origin xyz="0.11913 -0.01106 -0.20363" rpy="0 0 0"/>
      <mass value="1.49"/>
      <inertia ixx="0.0132328" ixy="0.00043546" ixz="0.00693569" iyy="0.01766137" iyz="-0.00079087" izz="0.00501698"/>
    </inertial>
    <collision>
      <origin xyz="0.078 0 -0.12" rpy="0 -0.55 0"/>
      <geometry><cylinder radius="0.015" length="0.26"/></geometry>
    </collision>
  </link>
  <joint name="knee_R_Joint" type="revolute">
    <origin xyz="-0.15 0.0205 -0.25981" rpy="0 0 0"/>
    <parent link="hip_R_Link"/>
    <child link="knee_R_Link"/>
    <axis xyz="0 1.0 0"/>
    <limit lower="-1.361357" upper="0.872665" effort="80" velocity="15"/>
  </joint>
  <link name="wheel_R_Link">
    <inertial>
      <origin xyz="3e-05 -0.00807 -2e-05" rpy="0 0 0"/>
      <mass value="1.08"/>
      <inertia ixx="0.00515512" ixy="-1e-08" ixz="-9.7e-07" iyy="0.00974272" iyz="1e-08" izz="0.005154"/>
    </inertial>
    <collision>
      <origin xyz="0 -0.00707 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.127" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="wheel_R_Joint" type="continuous">
    <origin xyz="0.15 -0.0435 -0.25981" rpy="0 0 0"/>
    <parent link="knee_R_Link"/>
    <child link="wheel_R_Link"/>
    <axis xyz="0 1.0 0"/>
    <limit effort="40" velocity="40"/>
    <dynamics damping="0" friction="0.01"/>
  </joint>
  <transmission name="abad_L_Trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="abad_L_Joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="abad_L_Motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="hip_L_Trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="hip_L_Joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="hip_L_Motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="knee_L_Trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="knee_L_Joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="knee_L_Motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="wheel_L_Trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="wheel_L_Joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="wheel_L_Motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="abad_R_Trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="abad_R_Joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="abad_R_Motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="hip_R_Trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="hip_R_Joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="hip_R_Motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="knee_R_Trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="knee_R_Joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="knee_R_Motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="wheel_R_Trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="wheel_R_Joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="wheel_R_Motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
</robot>
