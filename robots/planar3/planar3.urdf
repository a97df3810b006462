<?xml version="1.0"?>
<!-- A planar arm of three links moving in the horizontal plane z = 0, built from boxes
     and cylinders (no meshes). Joint 1 is continuous (the whole arm can swing all the way
     round); joints 2 and 3 are revolute. Link lengths 0.4, 0.35, 0.25 m (reach 1.0 m).
     The tool link sits at the tip of link 3, so it is the end effector of the "arm" group. -->
<robot name="planar3">
  <link name="base_link">
    <collision>
      <geometry><cylinder radius="0.06" length="0.06"/></geometry>
    </collision>
  </link>
  <joint name="joint1" type="continuous">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <geometry><box size="0.4 0.04 0.04"/></geometry>
    </collision>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="10" velocity="2"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0.175 0 0" rpy="0 0 0"/>
      <geometry><box size="0.35 0.04 0.04"/></geometry>
    </collision>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.35 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="10" velocity="2"/>
  </joint>
  <link name="link3">
    <collision>
      <origin xyz="0.125 0 0" rpy="0 0 0"/>
      <geometry><box size="0.25 0.04 0.04"/></geometry>
    </collision>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="link3"/>
    <child link="tool"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
