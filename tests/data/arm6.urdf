<?xml version="1.0"?>
<!--
  arm6: a 6-joint arm written only for ikbench's tests of the user's-own-robot path (scenario
  `robot: arm6.urdf`). Not a real robot: plain numbers, chosen so that the arm is redundant by 3
  for the position task, its joints have different velocity limits, and its flange hangs off
  fixed joints (tool_link, two fixed joints past the last moving one, the kind of link MuJoCo's
  own URDF importer fuses away). camera_link is a fixed side branch off link_2 (allowed: only
  moving joints must lie on the root -> ee_link chain). Stretched along z at q = 0:
  0.1 + 0.25 + 0.3 + 0.25 + 0.08 + 0.05 + flange 0.04 + tool 0.02 m.
-->
<robot name="arm6">
  <link name="base_link">
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.06" length="0.1"/></geometry></collision>
  </link>
  <joint name="a1" type="revolute">
    <parent link="base_link"/><child link="link_1"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="1.5" effort="100"/>
  </joint>
  <link name="link_1">
    <inertial><origin xyz="0 0 0.1"/><mass value="2.5"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.005"/></inertial>
    <collision><origin xyz="0 0 0.125"/><geometry><cylinder radius="0.05" length="0.25"/></geometry></collision>
  </link>
  <joint name="a2" type="revolute">
    <parent link="link_1"/><child link="link_2"/>
    <origin xyz="0 0 0.25"/><axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" velocity="1.2" effort="100"/>
  </joint>
  <link name="link_2">
    <inertial><origin xyz="0 0 0.15"/><mass value="2.0"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.004"/></inertial>
    <collision><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.045" length="0.3"/></geometry></collision>
  </link>
  <joint name="camera_mount" type="fixed">
    <parent link="link_2"/><child link="camera_link"/>
    <origin xyz="0.05 0 0.1" rpy="0 0.3 0"/>
  </joint>
  <link name="camera_link">
    <inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
  </link>
  <joint name="a3" type="revolute">
    <parent link="link_2"/><child link="link_3"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" velocity="1.8" effort="60"/>
  </joint>
  <link name="link_3">
    <inertial><origin xyz="0 0 0.12"/><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/></inertial>
    <collision><origin xyz="0 0 0.125"/><geometry><cylinder radius="0.04" length="0.25"/></geometry></collision>
  </link>
  <joint name="a4" type="revolute">
    <parent link="link_3"/><child link="link_4"/>
    <origin xyz="0 0 0.25"/><axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" velocity="2.5" effort="30"/>
  </joint>
  <link name="link_4">
    <inertial><origin xyz="0 0 0.04"/><mass value="0.8"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/></inertial>
    <collision><origin xyz="0 0 0.04"/><geometry><box size="0.06 0.06 0.08"/></geometry></collision>
  </link>
  <joint name="a5" type="revolute">
    <parent link="link_4"/><child link="link_5"/>
    <origin xyz="0 0 0.08" rpy="0 0 0.5"/><axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" velocity="3.0" effort="10"/>
  </joint>
  <link name="link_5">
    <inertial><origin xyz="0 0 0.02"/><mass value="0.3"/><inertia ixx="3e-4" ixy="0" ixz="0" iyy="3e-4" iyz="0" izz="2e-4"/></inertial>
    <collision><origin xyz="0 0 0.02"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="a6" type="revolute">
    <parent link="link_5"/><child link="link_6"/>
    <origin xyz="0 0 0.05"/><axis xyz="1 0 0"/>
    <limit lower="-2.0" upper="2.0" velocity="3.2" effort="10"/>
  </joint>
  <link name="link_6">
    <inertial><origin xyz="0 0 0.02" rpy="0.1 0.2 0.3"/><mass value="0.2"/><inertia ixx="2e-4" ixy="1e-5" ixz="0" iyy="2e-4" iyz="0" izz="1e-4"/></inertial>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="link_6"/><child link="flange"/>
    <origin xyz="0 0 0.04" rpy="0 0 1.0"/>
  </joint>
  <link name="flange"/>
  <joint name="tool_joint" type="fixed">
    <parent link="flange"/><child link="tool_link"/>
    <origin xyz="0.01 0 0.02" rpy="0.2 0 0"/>
  </joint>
  <link name="tool_link">
    <inertial><origin xyz="0 0 0.01"/><mass value="0.1"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
  </link>
</robot>
