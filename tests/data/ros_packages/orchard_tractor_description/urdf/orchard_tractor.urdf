<?xml version="1.0"?>
<!--
  A narrow orchard tractor written the way ROS description packages usually
  are (a test model for rowsim's link roles, tests/run/third_party_tractor_test.cpp):
  base_link at the rear axle centre, wheels wheel_fl ... wheel_rr, no hitch
  link (the hitch point is given as tractor.hitch_xyz_m), the rear wheels
  with visual cylinders only (rowsim takes their size from them, with a
  warning), the hood mesh a package:// URI. Rear tyres 0.52 m x 0.28 m,
  front 0.30 m x 0.14 m, wheelbase 1.60 m, tread 1.20 m, 1200 kg body.
  Run it with
    tractor.urdf: tests/data/ros_packages/orchard_tractor_description/urdf/orchard_tractor.urdf
    models.package_path: tests/data/ros_packages
    tractor.chassis_link: base_link
    tractor.wheel_links: wheel_fl, wheel_fr, wheel_rl, wheel_rr
    tractor.hitch_xyz_m: -0.65, 0, -0.10
-->
<robot name="orchard_tractor">
  <link name="base_link">
    <inertial>
      <origin xyz="0.70 0 0.15" rpy="0 0 0"/>
      <mass value="1200"/>
      <inertia ixx="145.0" ixy="0" ixz="0" iyy="548.0" iyz="0" izz="565.0"/>
    </inertial>
    <visual>
      <origin xyz="0.75 0 0.2" rpy="0 0 0"/>
      <geometry><box size="2.0 0.7 0.5"/></geometry>
      <material name="red"><color rgba="0.7 0.1 0.1 1"/></material>
    </visual>
    <visual>
      <origin xyz="1.4 0 0.5" rpy="0 0 0"/>
      <geometry><mesh filename="package://orchard_tractor_description/meshes/hood.obj"/></geometry>
      <material name="red"/>
    </visual>
  </link>
  <link name="wheel_fl">
    <inertial>
      <mass value="18"/>
      <inertia ixx="0.5569" ixy="0" ixz="0" iyy="1.0550" iyz="0" izz="0.5569"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.3" length="0.14"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.3" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="wheel_fl_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_fl"/>
    <origin xyz="1.6 0.6 -0.22" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="wheel_fr">
    <inertial>
      <mass value="18"/>
      <inertia ixx="0.5569" ixy="0" ixz="0" iyy="1.0550" iyz="0" izz="0.5569"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.3" length="0.14"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.3" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="wheel_fr_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_fr"/>
    <origin xyz="1.6 -0.6 -0.22" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="wheel_rl">
    <inertial>
      <mass value="55"/>
      <inertia ixx="5.2020" ixy="0" ixz="0" iyy="9.6854" iyz="0" izz="5.2020"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.52" length="0.28"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
  </link>
  <joint name="wheel_rl_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_rl"/>
    <origin xyz="0 0.6 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="wheel_rr">
    <inertial>
      <mass value="55"/>
      <inertia ixx="5.2020" ixy="0" ixz="0" iyy="9.6854" iyz="0" izz="5.2020"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.52" length="0.28"/></geometry>
      <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
    </visual>
  </link>
  <joint name="wheel_rr_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_rr"/>
    <origin xyz="0 -0.6 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>
