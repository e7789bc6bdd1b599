<?xml version="1.0"?>
<!-- tests: a 3-joint arm without <inertial> on any link (kinematic runs only) -->
<robot name="no_inertia">
  <link name="base_link"></link>
  <link name="l1"></link>
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="l1"/><origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2.8" upper="2.8" effort="100" velocity="2"/></joint>
  <link name="l2"></link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.8" upper="2.8" effort="100" velocity="2"/></joint>
  <link name="l3"></link>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0 0 0.4" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.8" upper="2.8" effort="100" velocity="2"/></joint>
  <link name="tool"></link>
  <joint name="tool_joint" type="fixed"><parent link="l3"/><child link="tool"/><origin xyz="0 0 0.4" rpy="0 0 0"/></joint>
</robot>
