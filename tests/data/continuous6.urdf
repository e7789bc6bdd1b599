<?xml version="1.0"?>
<!-- tests: a 6-joint arm (UR-like geometry) whose joints shoulder_pan, wrist_1 and wrist_3 are
     continuous, with a revolute finger on the tool -->
<robot name="continuous6">
  <link name="base_link"><inertial><origin xyz="0 0 0.05"/><mass value="4"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="shoulder_link"><inertial><origin xyz="0 0 0.1"/><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="shoulder_pan" type="continuous"><parent link="base_link"/><child link="shoulder_link"/><origin xyz="0 0 0.1625" rpy="0 0 0"/><axis xyz="0 0 1"/><limit effort="150" velocity="3.15"/></joint>
  <link name="upper_arm_link"><inertial><origin xyz="0 0 0.1"/><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="shoulder_lift" type="revolute"><parent link="shoulder_link"/><child link="upper_arm_link"/><origin xyz="0 0.138 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3.14" upper="3.14" effort="100" velocity="3.15"/></joint>
  <link name="forearm_link"><inertial><origin xyz="0 0 0.1"/><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="elbow" type="revolute"><parent link="upper_arm_link"/><child link="forearm_link"/><origin xyz="0 -0.131 0.425" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="2.5" effort="100" velocity="3.15"/></joint>
  <link name="wrist_1_link"><inertial><origin xyz="0 0 0.1"/><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="wrist_1" type="continuous"><parent link="forearm_link"/><child link="wrist_1_link"/><origin xyz="0 0 0.392" rpy="0 0 0"/><axis xyz="0 1 0"/><limit effort="150" velocity="3.15"/></joint>
  <link name="wrist_2_link"><inertial><origin xyz="0 0 0.1"/><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="wrist_2" type="revolute"><parent link="wrist_1_link"/><child link="wrist_2_link"/><origin xyz="0 0.127 0" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-6.28" upper="6.28" effort="100" velocity="3.15"/></joint>
  <link name="wrist_3_link"><inertial><origin xyz="0 0 0.1"/><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="wrist_3" type="continuous"><parent link="wrist_2_link"/><child link="wrist_3_link"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/><limit effort="150" velocity="3.15"/></joint>
  <link name="tool0"></link>
  <joint name="tool_joint" type="fixed"><parent link="wrist_3_link"/><child link="tool0"/><origin xyz="0 0.1 0" rpy="-1.5707963267948966 0 0"/></joint>
  <link name="finger"><inertial><origin xyz="0 0 0.02"/><mass value="0.05"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <joint name="finger_joint" type="revolute"><parent link="tool0"/><child link="finger"/><origin xyz="0 0.02 0.02" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="0" upper="0.8" effort="100" velocity="1"/></joint>
</robot>
