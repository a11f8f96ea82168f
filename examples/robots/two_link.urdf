<?xml version="1.0"?>
<!-- A two-link arm in the vertical x-z plane: both joints turn about y, gravity is -z, and at
     q = 0 both links point straight up (x = 0 is the vertical). Uniform rods: link 1 is 0.3 m
     and 1.0 kg, link 2 is 0.25 m and 0.6 kg, 0.02 m in radius; a 0.2 kg tool is fixed at the
     tip (merged into link 2). Illustrative numbers of a light laboratory arm. -->
<robot name="two_link">
  <link name="base"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="50" velocity="5"/>
  </joint>
  <link name="upper">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0076" ixy="0" ixz="0" iyy="0.0076" iyz="0" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper"/>
    <child link="fore"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="30" velocity="5"/>
  </joint>
  <link name="fore">
    <inertial>
      <origin xyz="0 0 0.125" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.003185" ixy="0" ixz="0" iyy="0.003185" iyz="0" izz="0.00012"/>
    </inertial>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="fore"/>
    <child link="tool"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
  </joint>
  <link name="tool">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.00005"/>
    </inertial>
  </link>
</robot>
