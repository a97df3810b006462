<?xml version="1.0"?>
<!-- A planar arm of two links moving in the horizontal plane z = 0, built from boxes and
     a cylinder (no meshes): a shoulder (joint1) and an elbow (joint2), both revolute, links
     0.5 m each (reach 1.0 m). The tool link sits at the tip of the forearm. With two
     joints every tool position in reach but the farthest has exactly two arm poses, elbow
     left and elbow right, which meet where the arm is stretched (joint2 = 0). -->
<robot name="planar2">
  <link name="base_link">
    <collision>
      <geometry><cylinder radius="0.06" length="0.06"/></geometry>
    </collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="10" velocity="2"/>
  </joint>
  <link name="upper_arm">
    <collision>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <geometry><box size="0.5 0.04 0.04"/></geometry>
    </collision>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="10" velocity="2"/>
  </joint>
  <link name="forearm">
    <collision>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <geometry><box size="0.5 0.04 0.04"/></geometry>
    </collision>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="forearm"/>
    <child link="tool"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
