<?xml version="1.0"?>
<!-- The single flexible link of Markus, "Flatness based Feed-forward Control of a Flexible
     Robot Arm under Gravity and Joint Friction" (Table 1: Quanser rotary flexible joint) as a
     one-joint chain. The hub turns about the horizontal x axis; at q = 0 the link hangs down
     with its centre of mass h = 0.06 m below the axis. Table 1's JL = 0.0059 kg m^2 is about
     the axis, so the inertia about the centre of mass is JL - m h^2 = 0.0044492 kg m^2. -->
<robot name="paper_arm">
  <link name="base"/>
  <joint name="hub" type="continuous">
    <parent link="base"/>
    <child link="link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="link">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.403"/>
      <inertia ixx="0.0044492" ixy="0" ixz="0" iyy="0.0044492" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
</robot>
