<?xml version="1.0"?>
<!--
  Rear-mounted row cultivator on a hydraulic side-shift slide, for rowsim.

  The slide sits between the tractor's lower links and the implement's
  lower-link hitch; its cylinder shifts the whole implement sideways.
  Figures are class figures and assumptions, justified in docs/models.md.

  Units: SI (m, kg, kg m^2, N, m/s). Frames: x forward, y left, z up.
  The root link `hitch_frame` attaches to the tractor's `hitch` link: its frame
  coincides with the tractor's lower-link hitch point, 0.45 m above the ground.
  The simulator relies on these names: hitch_frame, side_shift,
  implement_frame, sensor_mount, laser_sensor.
-->
<robot name="side_shift_implement">

  <material name="steel_grey"><color rgba="0.45 0.46 0.48 1"/></material>
  <material name="implement_blue"><color rgba="0.12 0.30 0.62 1"/></material>
  <material name="hydraulic_black"><color rgba="0.10 0.10 0.10 1"/></material>
  <material name="chrome"><color rgba="0.80 0.82 0.85 1"/></material>
  <material name="sensor_yellow"><color rgba="0.95 0.80 0.10 1"/></material>

  <!-- Fixed part of the slide: the Category 1 lower-link pins (683 mm apart),
       the top-link mast (460 mm) and the lateral rail with the cylinder
       barrel. 45 kg; inertia: box 0.15 m x 0.8 m x 0.5 m. -->
  <link name="hitch_frame">
    <inertial>
      <origin xyz="-0.05 0 0.10" rpy="0 0 0"/>
      <mass value="45"/>
      <inertia ixx="3.338" ixy="0" ixz="0" iyy="1.022" iyz="0" izz="2.484"/>
    </inertial>
    <visual name="rail">
      <origin xyz="-0.06 0 0" rpy="0 0 0"/>
      <geometry><box size="0.10 1.00 0.12"/></geometry>
      <material name="steel_grey"/>
    </visual>
    <visual name="lower_pin_left">
      <origin xyz="0 0.3415 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.011" length="0.08"/></geometry>
      <material name="chrome"/>
    </visual>
    <visual name="lower_pin_right">
      <origin xyz="0 -0.3415 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.011" length="0.08"/></geometry>
      <material name="chrome"/>
    </visual>
    <visual name="mast_left">
      <origin xyz="-0.06 0.06 0.26" rpy="0 0 0"/>
      <geometry><box size="0.04 0.02 0.40"/></geometry>
      <material name="steel_grey"/>
    </visual>
    <visual name="mast_right">
      <origin xyz="-0.06 -0.06 0.26" rpy="0 0 0"/>
      <geometry><box size="0.04 0.02 0.40"/></geometry>
      <material name="steel_grey"/>
    </visual>
    <!-- Cylinder barrel, 40 mm bore (60 mm outside), fixed to the rail's
         right end; its rod pushes the carriage to the left (+y). -->
    <visual name="cylinder_barrel">
      <origin xyz="-0.06 -0.28 0.10" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.030" length="0.40"/></geometry>
      <material name="hydraulic_black"/>
    </visual>
  </link>

  <!-- The side shift: the carriage slides on the rail 0.12 m behind the
       hitch pins. Stroke +-150 mm. Effort: 14 MPa relief pressure on the
       40 mm piston, 14e6 Pa x pi/4 x 0.040^2 m^2 = 17.59 kN, rounded. The
       velocity limit is the valve's full flow, above the calibrated speeds. -->
  <joint name="side_shift" type="prismatic">
    <parent link="hitch_frame"/>
    <child link="implement_frame"/>
    <origin xyz="-0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.15" upper="0.15" effort="17600" velocity="0.3"/>
  </joint>

  <!-- Carriage and cultivator frame: front and rear toolbars 1.8 m wide (three
       600 mm rows), a centre beam, three shanks with sweeps working between
       the rows 50 mm deep. Frame origin: carriage centre at the hitch height.
       200 kg; inertia: box 0.8 m x 1.8 m x 0.6 m. -->
  <link name="implement_frame">
    <inertial>
      <origin xyz="-0.45 0 0" rpy="0 0 0"/>
      <mass value="200"/>
      <inertia ixx="60.00" ixy="0" ixz="0" iyy="16.67" iyz="0" izz="64.67"/>
    </inertial>
    <visual name="carriage">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.40 0.20"/></geometry>
      <material name="steel_grey"/>
    </visual>
    <!-- Piston rod, 22 mm, from inside the barrel to the carriage clevis. -->
    <visual name="cylinder_rod">
      <origin xyz="0.06 -0.08 0.10" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.011" length="0.36"/></geometry>
      <material name="chrome"/>
    </visual>
    <visual name="rod_clevis">
      <origin xyz="0.04 0.10 0.10" rpy="0 0 0"/>
      <geometry><box size="0.06 0.04 0.06"/></geometry>
      <material name="steel_grey"/>
    </visual>
    <visual name="front_toolbar">
      <origin xyz="-0.10 0 0.10" rpy="0 0 0"/>
      <geometry><box size="0.10 1.80 0.10"/></geometry>
      <material name="implement_blue"/>
    </visual>
    <visual name="centre_beam">
      <origin xyz="-0.40 0 0.10" rpy="0 0 0"/>
      <geometry><box size="0.60 0.10 0.10"/></geometry>
      <material name="implement_blue"/>
    </visual>
    <visual name="rear_toolbar">
      <origin xyz="-0.75 0 0.10" rpy="0 0 0"/>
      <geometry><box size="0.10 1.80 0.10"/></geometry>
      <material name="implement_blue"/>
    </visual>
    <visual name="shank_left">
      <origin xyz="-0.78 0.60 -0.20" rpy="0 0 0"/>
      <geometry><box size="0.03 0.025 0.60"/></geometry>
      <material name="implement_blue"/>
    </visual>
    <visual name="shank_centre">
      <origin xyz="-0.78 0 -0.20" rpy="0 0 0"/>
      <geometry><box size="0.03 0.025 0.60"/></geometry>
      <material name="implement_blue"/>
    </visual>
    <visual name="shank_right">
      <origin xyz="-0.78 -0.60 -0.20" rpy="0 0 0"/>
      <geometry><box size="0.03 0.025 0.60"/></geometry>
      <material name="implement_blue"/>
    </visual>
    <visual name="sweep_left">
      <origin xyz="-0.74 0.60 -0.495" rpy="0 0 0"/>
      <geometry><box size="0.15 0.20 0.01"/></geometry>
      <material name="chrome"/>
    </visual>
    <visual name="sweep_centre">
      <origin xyz="-0.74 0 -0.495" rpy="0 0 0"/>
      <geometry><box size="0.15 0.20 0.01"/></geometry>
      <material name="chrome"/>
    </visual>
    <visual name="sweep_right">
      <origin xyz="-0.74 -0.60 -0.495" rpy="0 0 0"/>
      <geometry><box size="0.15 0.20 0.01"/></geometry>
      <material name="chrome"/>
    </visual>
    <collision name="frame">
      <origin xyz="-0.40 0 0.10" rpy="0 0 0"/>
      <geometry><box size="0.80 1.80 0.10"/></geometry>
    </collision>
  </link>

  <!-- Crop-row sensor: laser displacement sensor and 6-face polygon mirror.
       The link frame's origin is on the mirror's axis, which is parallel to
       x: the beam points down (-z) at detection angle 0 and sweeps in the
       y-z plane. Placed at the frame centre under the centre beam, 0.40 m
       behind the hitch pins and 0.05 m below them (0.40 m above the soil).
       The simulator overrides the height (400 mm above the soil) and the
       lateral offset (0 mm for a line-marker groove, 300 mm left for a crop
       row) from the scenario. 3 kg; inertia: box 0.16 m x 0.14 m x 0.16 m. -->
  <joint name="sensor_mount" type="fixed">
    <parent link="implement_frame"/>
    <child link="laser_sensor"/>
    <origin xyz="-0.28 0 -0.05" rpy="0 0 0"/>
  </joint>
  <link name="laser_sensor">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.0113" ixy="0" ixz="0" iyy="0.0128" iyz="0" izz="0.0113"/>
    </inertial>
    <visual name="housing">
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.16 0.14 0.16"/></geometry>
      <material name="sensor_yellow"/>
    </visual>
    <visual name="window">
      <origin xyz="0 0 -0.061" rpy="0 0 0"/>
      <geometry><box size="0.10 0.12 0.002"/></geometry>
      <material name="hydraulic_black"/>
    </visual>
  </link>

</robot>
