<?xml version="1.0"?>
<!--
  A compact tractor written the way ROS description packages usually are
  (a test model for rowsim's link roles, tests/run/third_party_tractor_test.cpp):
  a massless base_footprint on the ground, base_link at the body's centre
  (0.90 m ahead of the rear axle, 0.20 m above it), wheels named *_wheel,
  the hitch link three_point_hitch, the hood mesh a package:// URI.
  Rear tyres 0.60 m x 0.34 m, front 0.36 m x 0.17 m, wheelbase 1.90 m,
  tread 1.20 m, 1500 kg body. Run it with
    tractor.urdf: tests/data/ros_packages/compact_tractor_description/urdf/compact_tractor.urdf
    models.package_path: tests/data/ros_packages
    tractor.chassis_link: base_link
    tractor.wheel_links: front_left_wheel, front_right_wheel, rear_left_wheel, rear_right_wheel
    tractor.hitch_link: three_point_hitch
-->
<robot name="compact_tractor">
  <link name="base_footprint"/>
  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0.90 0 0.80" rpy="0 0 0"/>
  </joint>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1500"/>
      <inertia ixx="226.2" ixy="0" ixz="0" iyy="821.2" iyz="0" izz="845.0"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><box size="2.2 0.8 0.6"/></geometry>
      <material name="green"><color rgba="0.1 0.5 0.2 1"/></material>
    </visual>
    <visual>
      <origin xyz="0.9 0 0.45" rpy="0 0 0"/>
      <geometry><mesh filename="package://compact_tractor_description/meshes/hood.obj"/></geometry>
      <material name="green"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><box size="2.2 0.8 0.6"/></geometry>
    </collision>
  </link>
  <link name="front_left_wheel">
    <inertial>
      <mass value="25"/>
      <inertia ixx="1.1152" ixy="0" ixz="0" iyy="2.1101" iyz="0" izz="1.1152"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.36" length="0.17"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.36" length="0.17"/></geometry>
    </collision>
  </link>
  <joint name="front_left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="front_left_wheel"/>
    <origin xyz="1.0 0.6 -0.44" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="front_right_wheel">
    <inertial>
      <mass value="25"/>
      <inertia ixx="1.1152" ixy="0" ixz="0" iyy="2.1101" iyz="0" izz="1.1152"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.36" length="0.17"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.36" length="0.17"/></geometry>
    </collision>
  </link>
  <joint name="front_right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="front_right_wheel"/>
    <origin xyz="1.0 -0.6 -0.44" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="rear_left_wheel">
    <inertial>
      <mass value="70"/>
      <inertia ixx="8.8801" ixy="0" ixz="0" iyy="16.4115" iyz="0" izz="8.8801"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.6" length="0.34"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.6" length="0.34"/></geometry>
    </collision>
  </link>
  <joint name="rear_left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_left_wheel"/>
    <origin xyz="-0.9 0.6 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="rear_right_wheel">
    <inertial>
      <mass value="70"/>
      <inertia ixx="8.8801" ixy="0" ixz="0" iyy="16.4115" iyz="0" izz="8.8801"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.6" length="0.34"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.6" length="0.34"/></geometry>
    </collision>
  </link>
  <joint name="rear_right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="rear_right_wheel"/>
    <origin xyz="-0.9 -0.6 -0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="three_point_hitch"/>
  <joint name="three_point_hitch_joint" type="fixed">
    <parent link="base_link"/>
    <child link="three_point_hitch"/>
    <origin xyz="-1.62 0 -0.32" rpy="0 0 0"/>
  </joint>
</robot>
