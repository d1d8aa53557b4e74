<?xml version="1.0"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- The 3-DOF leg robot of configs/robots/three-dof-leg.json as a URDF: hip yaw about z at each pivot, coxa 0.05 m,
     hip pitch and knee about the leg's horizontal normal, femur 0.30 m, tibia 0.35 m; legs straight out sideways at zero. -->
<robot name="three-dof-leg">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="10.0"/>
      <inertia ixx="0.2167" ixy="0" ixz="0" iyy="0.8417" iyz="0" izz="1.0417"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="1.0 0.5 0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="1.0 0.5 0.1"/></geometry>
    </collision>
  </link>
  <joint name="LF_hip_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="LF_coxa"/>
    <origin xyz="0.5 0.25 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.6" upper="0.6" effort="50" velocity="5"/>
  </joint>
  <link name="LF_coxa">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.04"/></geometry>
    </collision>
  </link>
  <joint name="LF_hip_pitch" type="revolute">
    <parent link="LF_coxa"/>
    <child link="LF_femur"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="1.2" effort="50" velocity="5"/>
  </joint>
  <link name="LF_femur">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.03 0.03"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.03 0.03"/></geometry>
    </collision>
  </link>
  <joint name="LF_knee" type="revolute">
    <parent link="LF_femur"/>
    <child link="LF_tibia"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.4" effort="50" velocity="5"/>
  </joint>
  <link name="LF_tibia">
    <inertial>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <geometry><box size="0.35 0.025 0.025"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <geometry><box size="0.35 0.025 0.025"/></geometry>
    </collision>
  </link>
  <joint name="LF_foot_fixed" type="fixed">
    <parent link="LF_tibia"/>
    <child link="LF_foot"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
  </joint>
  <link name="LF_foot">
  </link>
  <joint name="RF_hip_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="RF_coxa"/>
    <origin xyz="0.5 -0.25 0" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.6" upper="0.6" effort="50" velocity="5"/>
  </joint>
  <link name="RF_coxa">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.04"/></geometry>
    </collision>
  </link>
  <joint name="RF_hip_pitch" type="revolute">
    <parent link="RF_coxa"/>
    <child link="RF_femur"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="1.2" effort="50" velocity="5"/>
  </joint>
  <link name="RF_femur">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.03 0.03"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.03 0.03"/></geometry>
    </collision>
  </link>
  <joint name="RF_knee" type="revolute">
    <parent link="RF_femur"/>
    <child link="RF_tibia"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.4" effort="50" velocity="5"/>
  </joint>
  <link name="RF_tibia">
    <inertial>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <geometry><box size="0.35 0.025 0.025"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <geometry><box size="0.35 0.025 0.025"/></geometry>
    </collision>
  </link>
  <joint name="RF_foot_fixed" type="fixed">
    <parent link="RF_tibia"/>
    <child link="RF_foot"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
  </joint>
  <link name="RF_foot">
  </link>
  <joint name="RR_hip_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="RR_coxa"/>
    <origin xyz="-0.5 -0.25 0" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.6" upper="0.6" effort="50" velocity="5"/>
  </joint>
  <link name="RR_coxa">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.04"/></geometry>
    </collision>
  </link>
  <joint name="RR_hip_pitch" type="revolute">
    <parent link="RR_coxa"/>
    <child link="RR_femur"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="1.2" effort="50" velocity="5"/>
  </joint>
  <link name="RR_femur">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.03 0.03"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.03 0.03"/></geometry>
    </collision>
  </link>
  <joint name="RR_knee" type="revolute">
    <parent link="RR_femur"/>
    <child link="RR_tibia"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.4" effort="50" velocity="5"/>
  </joint>
  <link name="RR_tibia">
    <inertial>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <geometry><box size="0.35 0.025 0.025"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <geometry><box size="0.35 0.025 0.025"/></geometry>
    </collision>
  </link>
  <joint name="RR_foot_fixed" type="fixed">
    <parent link="RR_tibia"/>
    <child link="RR_foot"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
  </joint>
  <link name="RR_foot">
  </link>
  <joint name="LR_hip_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="LR_coxa"/>
    <origin xyz="-0.5 0.25 0" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.6" upper="0.6" effort="50" velocity="5"/>
  </joint>
  <link name="LR_coxa">
    <inertial>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.025 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.04 0.04"/></geometry>
    </collision>
  </link>
  <joint name="LR_hip_pitch" type="revolute">
    <parent link="LR_coxa"/>
    <child link="LR_femur"/>
    <origin xyz="0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="1.2" effort="50" velocity="5"/>
  </joint>
  <link name="LR_femur">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.03 0.03"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.03 0.03"/></geometry>
    </collision>
  </link>
  <joint name="LR_knee" type="revolute">
    <parent link="LR_femur"/>
    <child link="LR_tibia"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="2.4" effort="50" velocity="5"/>
  </joint>
  <link name="LR_tibia">
    <inertial>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <geometry><box size="0.35 0.025 0.025"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <geometry><box size="0.35 0.025 0.025"/></geometry>
    </collision>
  </link>
  <joint name="LR_foot_fixed" type="fixed">
    <parent link="LR_tibia"/>
    <child link="LR_foot"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
  </joint>
  <link name="LR_foot">
  </link>
</robot>
