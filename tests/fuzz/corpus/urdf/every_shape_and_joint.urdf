<?xml version="1.0"?>
<robot name="every_kind">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="base">
    <inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="10"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <visual><origin xyz="0.1 0 0" rpy="0 0 1.57"/><geometry><mesh filename="meshes/bonnet.obj" scale="1 2 0.5"/></geometry>
      <material name="red"/></visual>
    <collision><geometry><box size="1 0.5 0.2"/></geometry></collision>
  </link>
  <link name="slide"><visual><geometry><cylinder radius="0.05" length="0.3"/></geometry>
    <material name="blue"><color rgba="0 0 1 0.5"/></material></visual></link>
  <link name="wheel"><collision><geometry><sphere radius="0.2"/></geometry></collision>
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="arm"/>
  <link name="free"/>
  <link name="plane"/>
  <joint name="slide_joint" type="prismatic"><parent link="base"/><child link="slide"/>
    <origin xyz="-0.5 0 0.2"/><axis xyz="0 1 0"/><limit lower="-0.15" upper="0.15" effort="5000" velocity="0.2"/></joint>
  <joint name="wheel_joint" type="continuous"><parent link="base"/><child link="wheel"/>
    <origin xyz="1 0.6 0" rpy="-1.5708 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="arm_joint" type="revolute"><parent link="slide"/><child link="arm"/>
    <axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="free_joint" type="floating"><parent link="arm"/><child link="free"/></joint>
  <joint name="plane_joint" type="planar"><parent link="base"/><child link="plane"/><axis xyz="0 0 1"/></joint>
</robot>
