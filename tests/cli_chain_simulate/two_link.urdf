<?xml version="1.0"?>
<!-- A planar two-link arm in the vertical x-z plane (both joints about y; q = 0 horizontal),
     for the chain simulate tests. -->
<robot name="two_link_test">
  <link name="base"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.2" upper="3.2" effort="50" velocity="10"/>
  </joint>
  <link name="upper">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.00032" ixy="0" ixz="0" iyy="0.00916" iyz="0" izz="0.00916"/>
    </inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper"/>
    <child link="fore"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.2" upper="3.2" effort="50" velocity="10"/>
  </joint>
  <link name="fore">
    <inertial>
      <origin xyz="0.12 0 0.01" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00009" ixy="0" ixz="0" iyy="0.0032" iyz="0" izz="0.0032"/>
    </inertial>
  </link>
</robot>
