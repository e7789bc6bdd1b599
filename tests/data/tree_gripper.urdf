<?xml version="1.0"?>
<!-- tests: a 7-joint arm with a fixed side branch and a two-finger gripper (prismatic fingers,
     the right one mimicking the left): the chain base_link -> flange is the arm alone -->
<robot name="tree_gripper">
  <link name="base_link"><inertial><origin xyz="0 0 0.05"/><mass value="4"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="mast"><inertial><origin xyz="0 0 0.2"/><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="camera"><inertial><origin xyz="0 0 0"/><mass value="0.2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="mast_joint" type="fixed"><parent link="base_link"/><child link="mast"/><origin xyz="-0.2 0 0" rpy="0 0 0"/></joint>
  <joint name="camera_joint" type="fixed"><parent link="mast"/><child link="camera"/><origin xyz="0 0 0.6" rpy="0 0.5 0"/></joint>
  <link name="link1"><inertial><origin xyz="0 0.01 0.1"/><mass value="2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="link1"/><origin xyz="0 0 0.31" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2.96" upper="2.96" effort="100" velocity="1.9"/></joint>
  <link name="link2"><inertial><origin xyz="0 0.01 0.1"/><mass value="2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.09" upper="2.09" effort="100" velocity="1.9"/></joint>
  <link name="link3"><inertial><origin xyz="0 0.01 0.1"/><mass value="2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0 0 0.4" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2.96" upper="2.96" effort="100" velocity="1.9"/></joint>
  <link name="link4"><inertial><origin xyz="0 0.01 0.1"/><mass value="2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j4" type="revolute"><parent link="link3"/><child link="link4"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/><limit lower="-2.09" upper="2.09" effort="100" velocity="1.9"/></joint>
  <link name="link5"><inertial><origin xyz="0 0.01 0.1"/><mass value="2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j5" type="revolute"><parent link="link4"/><child link="link5"/><origin xyz="0 0 0.39" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2.96" upper="2.96" effort="100" velocity="1.9"/></joint>
  <link name="link6"><inertial><origin xyz="0 0.01 0.1"/><mass value="2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j6" type="revolute"><parent link="link5"/><child link="link6"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.09" upper="2.09" effort="100" velocity="1.9"/></joint>
  <link name="link7"><inertial><origin xyz="0 0 0.02"/><mass value="0.4"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j7" type="revolute"><parent link="link6"/><child link="link7"/><origin xyz="0 0 0.078" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3.05" upper="3.05" effort="100" velocity="1.9"/></joint>
  <link name="flange"><inertial><origin xyz="0 0 0.005"/><mass value="0.05"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <joint name="flange_joint" type="fixed"><parent link="link7"/><child link="flange"/><origin xyz="0 0 0.05" rpy="0 0 0.3"/></joint>
  <link name="hand"><inertial><origin xyz="0 0 0.04"/><mass value="0.6"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="hand_joint" type="fixed"><parent link="link7"/><child link="hand"/><origin xyz="0 0 0.05" rpy="0 0 0"/></joint>
  <link name="finger_l"><inertial><origin xyz="0 0 0.03"/><mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <link name="finger_r"><inertial><origin xyz="0 0 0.03"/><mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <joint name="finger_left" type="prismatic"><parent link="hand"/><child link="finger_l"/><origin xyz="0 0.01 0.06" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.05" effort="100" velocity="0.2"/></joint>
  <joint name="finger_right" type="prismatic"><parent link="hand"/><child link="finger_r"/><origin xyz="0 -0.01 0.06" rpy="0 0 0"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.05" effort="100" velocity="0.2"/><mimic joint="finger_left" multiplier="1" offset="0"/></joint>
</robot>
