<?xml version="1.0"?>
<!-- tests: a 6-joint industrial arm whose shoulder (joint_2) sits 0.26 m off joint_1's axis, with
     a 0.2 m elbow offset; flange tool0 0.05 m beyond joint_6 -->
<robot name="offset_shoulder">
  <link name="base_link"><inertial><origin xyz="0 0 0.1"/><mass value="20"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial></link>
  <link name="link_1"><inertial><origin xyz="0 0 0.1"/><mass value="15"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial></link>
  <link name="link_2"><inertial><origin xyz="0 0 0.1"/><mass value="10"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial></link>
  <link name="link_3"><inertial><origin xyz="0 0 0.1"/><mass value="8"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial></link>
  <link name="link_4"><inertial><origin xyz="0 0 0.1"/><mass value="3"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial></link>
  <link name="link_5"><inertial><origin xyz="0 0 0.1"/><mass value="2"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial></link>
  <link name="link_6"><inertial><origin xyz="0 0 0.1"/><mass value="0.5"/><inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.05"/></inertial></link>
  <joint name="joint_1" type="revolute"><parent link="base_link"/><child link="link_1"/><origin xyz="0 0 0.4" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2.967" upper="2.967" effort="200" velocity="2.0"/></joint>
  <joint name="joint_2" type="revolute"><parent link="link_1"/><child link="link_2"/><origin xyz="0.26 0 0.275" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1.6" upper="2.6" effort="200" velocity="2.0"/></joint>
  <joint name="joint_3" type="revolute"><parent link="link_2"/><child link="link_3"/><origin xyz="0 0 0.7" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3.0" upper="1.4" effort="200" velocity="2.0"/></joint>
  <joint name="joint_4" type="revolute"><parent link="link_3"/><child link="link_4"/><origin xyz="0.3 0 0.2" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-3.3" upper="3.3" effort="200" velocity="3.0"/></joint>
  <joint name="joint_5" type="revolute"><parent link="link_4"/><child link="link_5"/><origin xyz="0.5 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.1" upper="2.1" effort="200" velocity="3.0"/></joint>
  <joint name="joint_6" type="revolute"><parent link="link_5"/><child link="link_6"/><origin xyz="0.1 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-6.0" upper="6.0" effort="200" velocity="4.0"/></joint>
  <link name="tool0"></link>
  <joint name="tool_joint" type="fixed"><parent link="link_6"/><child link="tool0"/><origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/></joint>
</robot>
