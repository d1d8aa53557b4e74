<?xml version="1.0"?>
<!-- SPDX-License-Identifier: MIT -->
<!-- the template of tests/data/urdf/bad/generate.sh, nothing wrong (a fuzz_urdf seed) -->
<robot name="mammal">
  <link name="trunk"><inertial><mass value="12.0"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="LF_hip_abduct" type="revolute">
    <parent link="trunk"/>
    <child link="LF_hip"/>
    <origin xyz="0.3 0.1 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="0.6" effort="30" velocity="20"/>
  </joint>
  <link name="LF_hip"><inertial><mass value="0.6"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="LF_thigh" type="revolute">
    <parent link="LF_hip"/>
    <child link="LF_thigh_link"/>
    <origin xyz="0 0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="30" velocity="20"/>
  </joint>
  <link name="LF_thigh_link"><inertial><mass value="1.0"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="LF_knee" type="revolute">
    <parent link="LF_thigh_link"/>
    <child link="LF_calf"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.4" effort="30" velocity="20"/>
  </joint>
  <link name="LF_calf"><inertial><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="LF_foot_fixed" type="fixed">
    <parent link="LF_calf"/>
    <child link="LF_foot"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
  </joint>
  <link name="LF_foot"/>
  <joint name="RF_hip_abduct" type="revolute">
    <parent link="trunk"/>
    <child link="RF_hip"/>
    <origin xyz="0.3 -0.1 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.2" effort="30" velocity="20"/>
  </joint>
  <link name="RF_hip"><inertial><mass value="0.6"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="RF_thigh" type="revolute">
    <parent link="RF_hip"/>
    <child link="RF_thigh_link"/>
    <origin xyz="0 -0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="30" velocity="20"/>
  </joint>
  <link name="RF_thigh_link"><inertial><mass value="1.0"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="RF_knee" type="revolute">
    <parent link="RF_thigh_link"/>
    <child link="RF_calf"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.4" effort="30" velocity="20"/>
  </joint>
  <link name="RF_calf"><inertial><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="RF_foot_fixed" type="fixed">
    <parent link="RF_calf"/>
    <child link="RF_foot"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
  </joint>
  <link name="RF_foot"/>
  <joint name="RR_hip_abduct" type="revolute">
    <parent link="trunk"/>
    <child link="RR_hip"/>
    <origin xyz="-0.3 -0.1 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.2" effort="30" velocity="20"/>
  </joint>
  <link name="RR_hip"><inertial><mass value="0.6"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="RR_thigh" type="revolute">
    <parent link="RR_hip"/>
    <child link="RR_thigh_link"/>
    <origin xyz="0 -0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="30" velocity="20"/>
  </joint>
  <link name="RR_thigh_link"><inertial><mass value="1.0"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="RR_knee" type="revolute">
    <parent link="RR_thigh_link"/>
    <child link="RR_calf"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.4" effort="30" velocity="20"/>
  </joint>
  <link name="RR_calf"><inertial><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="RR_foot_fixed" type="fixed">
    <parent link="RR_calf"/>
    <child link="RR_foot"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
  </joint>
  <link name="RR_foot"/>
  <joint name="LR_hip_abduct" type="revolute">
    <parent link="trunk"/>
    <child link="LR_hip"/>
    <origin xyz="-0.3 0.1 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="0.6" effort="30" velocity="20"/>
  </joint>
  <link name="LR_hip"><inertial><mass value="0.6"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="LR_thigh" type="revolute">
    <parent link="LR_hip"/>
    <child link="LR_thigh_link"/>
    <origin xyz="0 0.08 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="30" velocity="20"/>
  </joint>
  <link name="LR_thigh_link"><inertial><mass value="1.0"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="LR_knee" type="revolute">
    <parent link="LR_thigh_link"/>
    <child link="LR_calf"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.4" effort="30" velocity="20"/>
  </joint>
  <link name="LR_calf"><inertial><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="LR_foot_fixed" type="fixed">
    <parent link="LR_calf"/>
    <child link="LR_foot"/>
    <origin xyz="0 0 -0.25" rpy="0 0 0"/>
  </joint>
  <link name="LR_foot"/>
</robot>
