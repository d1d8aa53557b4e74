<?xml version="1.0"?>
<!-- SPDX-License-Identifier: MIT -->
<robot name="mammal">
  <link name="trunk"><inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="LF_hip_abduct" type="revolute">
