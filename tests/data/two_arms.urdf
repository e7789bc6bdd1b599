<?xml version="1.0"?>
<!-- tests: two 3-joint arms on a turning torso, two fingers each (the second mimics the first);
     chosen with base_link: torso and ee_link: left_tool, the chain is the left arm -->
<robot name="two_arms">
  <link name="base"><inertial><origin xyz="0 0 0.2"/><mass value="10"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="torso"><inertial><origin xyz="0 0 0.3"/><mass value="5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="torso_joint" type="revolute"><parent link="base"/><child link="torso"/><origin xyz="0 0 0.5" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1.5" upper="1.5" effort="100" velocity="1"/></joint>
  <link name="left_link1"><inertial><origin xyz="0 0 0.1"/><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="left_1" type="revolute"><parent link="torso"/><child link="left_link1"/><origin xyz="0 0.2 0.4" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2.5" upper="2.5" effort="100" velocity="2"/></joint>
  <link name="left_link2"><inertial><origin xyz="0 0 0.1"/><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="left_2" type="revolute"><parent link="left_link1"/><child link="left_link2"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="2.5" effort="100" velocity="2"/></joint>
  <link name="left_link3"><inertial><origin xyz="0 0 0.1"/><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="left_3" type="revolute"><parent link="left_link2"/><child link="left_link3"/><origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="2.5" effort="100" velocity="2"/></joint>
  <link name="left_tool"><inertial><origin xyz="0 0 0.01"/><mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <joint name="left_tool_joint" type="fixed"><parent link="left_link3"/><child link="left_tool"/><origin xyz="0 0 0.3" rpy="0 0 0"/></joint>
  <link name="left_finger_a"><inertial><origin xyz="0 0 0.02"/><mass value="0.05"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <link name="left_finger_b"><inertial><origin xyz="0 0 0.02"/><mass value="0.05"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <joint name="left_fa" type="prismatic"><parent link="left_tool"/><child link="left_finger_a"/><origin xyz="0 0.01 0.02" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="100" velocity="0.1"/></joint>
  <joint name="left_fb" type="prismatic"><parent link="left_tool"/><child link="left_finger_b"/><origin xyz="0 -0.01 0.02" rpy="0 0 0"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.04" effort="100" velocity="0.1"/><mimic joint="left_fa"/></joint>
  <link name="right_link1"><inertial><origin xyz="0 0 0.1"/><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="right_1" type="revolute"><parent link="torso"/><child link="right_link1"/><origin xyz="0 -0.2 0.4" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2.5" upper="2.5" effort="100" velocity="2"/></joint>
  <link name="right_link2"><inertial><origin xyz="0 0 0.1"/><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="right_2" type="revolute"><parent link="right_link1"/><child link="right_link2"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="2.5" effort="100" velocity="2"/></joint>
  <link name="right_link3"><inertial><origin xyz="0 0 0.1"/><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="right_3" type="revolute"><parent link="right_link2"/><child link="right_link3"/><origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="2.5" effort="100" velocity="2"/></joint>
  <link name="right_tool"><inertial><origin xyz="0 0 0.01"/><mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <joint name="right_tool_joint" type="fixed"><parent link="right_link3"/><child link="right_tool"/><origin xyz="0 0 0.3" rpy="0 0 0"/></joint>
  <link name="right_finger_a"><inertial><origin xyz="0 0 0.02"/><mass value="0.05"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <link name="right_finger_b"><inertial><origin xyz="0 0 0.02"/><mass value="0.05"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <joint name="right_fa" type="prismatic"><parent link="right_tool"/><child link="right_finger_a"/><origin xyz="0 0.01 0.02" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="100" velocity="0.1"/></joint>
  <joint name="right_fb" type="prismatic"><parent link="right_tool"/><child link="right_finger_b"/><origin xyz="0 -0.01 0.02" rpy="0 0 0"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.04" effort="100" velocity="0.1"/><mimic joint="right_fa"/></joint>
</robot>
