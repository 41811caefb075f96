<?xml version="1.0"?>
<!--
  Test copy of models/tractor/kubota_zl1_33.urdf laid out as a ROS package
  (zl1_description/urdf, zl1_description/meshes) whose bonnet mesh is a
  package:// URI: it loads with models.package_path naming tests/data/ros_packages.
-->
<!--
  Kubota ZL1-33 class compact tractor (33 PS) for rowsim.

  No drawings of the ZL1-33 were available: every figure below is a class
  figure for 30-35 PS compact tractors, chosen and justified in docs/models.md.

  Units: SI (m, kg, kg m^2, rad). Frames: x forward, y left, z up.
  The root link `chassis` has its frame at the REAR AXLE CENTRE, with z = 0 at
  the rear axle height; the ground is at z = -0.565 m (the rear tyre radius).
  The simulator relies on these names: chassis, wheel_front_left,
  wheel_front_right, wheel_rear_left, wheel_rear_right, hitch.
-->
<robot name="kubota_zl1_33">

  <material name="kubota_orange"><color rgba="0.96 0.45 0.05 1"/></material>
  <material name="tyre_black"><color rgba="0.07 0.07 0.07 1"/></material>
  <material name="steel_grey"><color rgba="0.45 0.46 0.48 1"/></material>
  <material name="seat_black"><color rgba="0.12 0.12 0.12 1"/></material>

  <!-- Body without wheels: 1250 kg of the 1410 kg machine. Centre of mass
       0.73 m ahead of the rear axle, so that with the wheels the whole
       tractor carries 40 % of its weight on the front axle (unballasted
       compact tractor). Inertia: solid box 2.4 m long, 1.0 m wide, 0.9 m high. -->
  <link name="chassis">
    <inertial>
      <origin xyz="0.73 0 0.15" rpy="0 0 0"/>
      <mass value="1250"/>
      <inertia ixx="188.5" ixy="0" ixz="0" iyy="684.4" iyz="0" izz="704.2"/>
    </inertial>

    <!-- Bonnet (hood): a mesh, from the dashboard at x = 0.45 m to the grille. -->
    <visual name="bonnet">
      <origin xyz="0.45 0 0.17" rpy="0 0 0"/>
      <geometry><mesh filename="package://zl1_description/meshes/bonnet.obj"/></geometry>
      <material name="kubota_orange"/>
    </visual>
    <visual name="grille">
      <origin xyz="2.03 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.08 0.50 0.44"/></geometry>
      <material name="steel_grey"/>
    </visual>
    <visual name="engine">
      <origin xyz="1.30 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="1.10 0.45 0.40"/></geometry>
      <material name="steel_grey"/>
    </visual>
    <visual name="transmission">
      <origin xyz="0.25 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="1.00 0.42 0.40"/></geometry>
      <material name="steel_grey"/>
    </visual>
    <visual name="front_axle_beam">
      <origin xyz="1.75 0 -0.235" rpy="0 0 0"/>
      <geometry><box size="0.15 1.00 0.12"/></geometry>
      <material name="steel_grey"/>
    </visual>
    <visual name="rear_axle_housing">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.08" length="1.00"/></geometry>
      <material name="steel_grey"/>
    </visual>
    <visual name="platform">
      <origin xyz="0.10 0 0.14" rpy="0 0 0"/>
      <geometry><box size="0.90 0.70 0.03"/></geometry>
      <material name="steel_grey"/>
    </visual>

    <!-- Fenders over the rear tyres: a top plate and an inner side plate each. -->
    <visual name="fender_left_top">
      <origin xyz="0 0.60 0.64" rpy="0 0 0"/>
      <geometry><box size="0.90 0.36 0.03"/></geometry>
      <material name="kubota_orange"/>
    </visual>
    <visual name="fender_left_side">
      <origin xyz="0 0.41 0.41" rpy="0 0 0"/>
      <geometry><box size="0.90 0.03 0.46"/></geometry>
      <material name="kubota_orange"/>
    </visual>
    <visual name="fender_right_top">
      <origin xyz="0 -0.60 0.64" rpy="0 0 0"/>
      <geometry><box size="0.90 0.36 0.03"/></geometry>
      <material name="kubota_orange"/>
    </visual>
    <visual name="fender_right_side">
      <origin xyz="0 -0.41 0.41" rpy="0 0 0"/>
      <geometry><box size="0.90 0.03 0.46"/></geometry>
      <material name="kubota_orange"/>
    </visual>

    <!-- Operator station. -->
    <visual name="seat_support">
      <origin xyz="-0.15 0 0.30" rpy="0 0 0"/>
      <geometry><box size="0.30 0.30 0.30"/></geometry>
      <material name="steel_grey"/>
    </visual>
    <visual name="seat_cushion">
      <origin xyz="-0.15 0 0.50" rpy="0 0 0"/>
      <geometry><box size="0.42 0.45 0.10"/></geometry>
      <material name="seat_black"/>
    </visual>
    <visual name="seat_backrest">
      <origin xyz="-0.38 0 0.72" rpy="0 0 0"/>
      <geometry><box size="0.08 0.45 0.40"/></geometry>
      <material name="seat_black"/>
    </visual>
    <visual name="dashboard">
      <origin xyz="0.50 0 0.50" rpy="0 0 0"/>
      <geometry><box size="0.25 0.50 0.35"/></geometry>
      <material name="kubota_orange"/>
    </visual>
    <!-- Steering column tilted 0.45 rad back from vertical; the wheel sits
         on its upper end, 1.5 m above the ground. -->
    <visual name="steering_column">
      <origin xyz="0.40 0 0.75" rpy="0 -0.45 0"/>
      <geometry><cylinder radius="0.03" length="0.40"/></geometry>
      <material name="steel_grey"/>
    </visual>
    <visual name="steering_wheel">
      <origin xyz="0.31 0 0.93" rpy="0 -0.45 0"/>
      <geometry><cylinder radius="0.19" length="0.03"/></geometry>
      <material name="seat_black"/>
    </visual>
    <visual name="exhaust">
      <origin xyz="1.20 -0.22 0.85" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.50"/></geometry>
      <material name="steel_grey"/>
    </visual>

    <!-- Two-post ROPS behind the seat, top 2.3 m above the ground. -->
    <visual name="rops_post_left">
      <origin xyz="-0.45 0.40 0.85" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="1.80"/></geometry>
      <material name="seat_black"/>
    </visual>
    <visual name="rops_post_right">
      <origin xyz="-0.45 -0.40 0.85" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="1.80"/></geometry>
      <material name="seat_black"/>
    </visual>
    <visual name="rops_top_bar">
      <origin xyz="-0.45 0 1.75" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.88"/></geometry>
      <material name="seat_black"/>
    </visual>

    <!-- Lower links of the 3-point hitch, from the axle housing to the
         lower-link ends (Category 1 spread 683 mm). -->
    <visual name="lower_link_left">
      <origin xyz="-0.40 0.30 -0.13" rpy="0 0 0"/>
      <geometry><box size="0.62 0.04 0.06"/></geometry>
      <material name="steel_grey"/>
    </visual>
    <visual name="lower_link_right">
      <origin xyz="-0.40 -0.30 -0.13" rpy="0 0 0"/>
      <geometry><box size="0.62 0.04 0.06"/></geometry>
      <material name="steel_grey"/>
    </visual>

    <!-- Body envelope between the wheels, for contacts of the body itself. -->
    <collision name="body">
      <origin xyz="0.83 0 0.225" rpy="0 0 0"/>
      <geometry><box size="2.55 0.80 0.95"/></geometry>
    </collision>
  </link>

  <!-- Front wheels: 6-14 tyres (radius 0.330 m, section 0.155 m) on 14 in rims.
       Wheelbase 1.75 m, tread 1.20 m; the front axle centre is 0.235 m below
       the rear axle so that all four tyres stand on the same ground. Tyre
       inertia: a thick ring from the rim (0.178 m) to the tread radius, 20 kg. -->
  <link name="wheel_front_left">
    <inertial>
      <mass value="20"/>
      <inertia ixx="0.743" ixy="0" ixz="0" iyy="1.406" iyz="0" izz="0.743"/>
    </inertial>
    <visual name="tyre">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.330" length="0.155"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <visual name="rim">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.170" length="0.165"/></geometry>
      <material name="kubota_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.330" length="0.155"/></geometry>
    </collision>
  </link>
  <joint name="wheel_front_left_joint" type="continuous">
    <parent link="chassis"/>
    <child link="wheel_front_left"/>
    <origin xyz="1.75 0.60 -0.235" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="wheel_front_right">
    <inertial>
      <mass value="20"/>
      <inertia ixx="0.743" ixy="0" ixz="0" iyy="1.406" iyz="0" izz="0.743"/>
    </inertial>
    <visual name="tyre">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.330" length="0.155"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <visual name="rim">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.170" length="0.165"/></geometry>
      <material name="kubota_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.330" length="0.155"/></geometry>
    </collision>
  </link>
  <joint name="wheel_front_right_joint" type="continuous">
    <parent link="chassis"/>
    <child link="wheel_front_right"/>
    <origin xyz="1.75 -0.60 -0.235" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <!-- Rear wheels: 12.4-24 tyres (radius 0.565 m, section 0.315 m) on 24 in
       rims, tread 1.20 m: two 600 mm rows between the rear tyres. Tyre
       inertia: a thick ring from the rim (0.305 m) to the tread radius, 60 kg. -->
  <link name="wheel_rear_left">
    <inertial>
      <mass value="60"/>
      <inertia ixx="6.680" ixy="0" ixz="0" iyy="12.37" iyz="0" izz="6.680"/>
    </inertial>
    <visual name="tyre">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.565" length="0.315"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <visual name="rim">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.300" length="0.325"/></geometry>
      <material name="kubota_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.565" length="0.315"/></geometry>
    </collision>
  </link>
  <joint name="wheel_rear_left_joint" type="continuous">
    <parent link="chassis"/>
    <child link="wheel_rear_left"/>
    <origin xyz="0 0.60 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="wheel_rear_right">
    <inertial>
      <mass value="60"/>
      <inertia ixx="6.680" ixy="0" ixz="0" iyy="12.37" iyz="0" izz="6.680"/>
    </inertial>
    <visual name="tyre">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.565" length="0.315"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <visual name="rim">
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.300" length="0.325"/></geometry>
      <material name="kubota_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.565" length="0.315"/></geometry>
    </collision>
  </link>
  <joint name="wheel_rear_right_joint" type="continuous">
    <parent link="chassis"/>
    <child link="wheel_rear_right"/>
    <origin xyz="0 -0.60 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <!-- Lower-link hitch point: midway between the lower-link ends with the
       hitch lowered to its working height, 0.70 m behind the rear axle and
       0.45 m above the ground (z = 0.45 - 0.565 = -0.115 m). The implement's
       `hitch_frame` coincides with this frame. -->
  <link name="hitch"/>
  <joint name="hitch_joint" type="fixed">
    <parent link="chassis"/>
    <child link="hitch"/>
    <origin xyz="-0.70 0 -0.115" rpy="0 0 0"/>
  </joint>

</robot>
