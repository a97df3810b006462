<?xml version="1.0"?>
<!-- A dual arm built from boxes and cylinders (no meshes): a torso 0.7 m tall with two
     planar arms at shoulder height (0.5 m), 0.3 m left and right of its axis, each a
     shoulder and an elbow turning about z (upper arm 0.4 m, forearm 0.3 m, a tool link at
     its tip). The SRDF's "both_arms" group has a chain per arm, so two tips. The
     forearms are cylinders lying along x: a cylinder's axis is z, hence the rpy. -->
<robot name="dual2">
  <link name="torso">
    <collision>
      <origin xyz="0 0 0.35" rpy="0 0 0"/>
      <geometry><box size="0.2 0.4 0.7"/></geometry>
    </collision>
  </link>
  <!-- The left arm: a shoulder turning about z at y = 0.3 m, 0.5 m up, then an elbow. -->
  <joint name="l_shoulder" type="revolute">
    <parent link="torso"/>
    <child link="l_upper_arm"/>
    <origin xyz="0 0.3 0.5" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="10" velocity="2"/>
  </joint>
  <link name="l_upper_arm">
    <collision>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <geometry><box size="0.4 0.05 0.05"/></geometry>
    </collision>
  </link>
  <joint name="l_elbow" type="revolute">
    <parent link="l_upper_arm"/>
    <child link="l_forearm"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="2"/>
  </joint>
  <link name="l_forearm">
    <collision>
      <origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="l_tool_joint" type="fixed">
    <parent link="l_forearm"/>
    <child link="l_tool"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="l_tool"/>
  <!-- The right arm: a shoulder turning about z at y = -0.3 m, 0.5 m up, then an elbow. -->
  <joint name="r_shoulder" type="revolute">
    <parent link="torso"/>
    <child link="r_upper_arm"/>
    <origin xyz="0 -0.3 0.5" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="10" velocity="2"/>
  </joint>
  <link name="r_upper_arm">
    <collision>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <geometry><box size="0.4 0.05 0.05"/></geometry>
    </collision>
  </link>
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper_arm"/>
    <child link="r_forearm"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="10" velocity="2"/>
  </joint>
  <link name="r_forearm">
    <collision>
      <origin xyz="0.15 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.3"/></geometry>
    </collision>
  </link>
  <joint name="r_tool_joint" type="fixed">
    <parent link="r_forearm"/>
    <child link="r_tool"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_tool"/>
</robot>
