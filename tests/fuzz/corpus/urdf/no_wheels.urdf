<?xml version="1.0"?>
<!-- A tractor model without wheels: the simulator must say which link is missing. -->
<robot name="no_wheels">
  <link name="chassis">
    <inertial><mass value="1000"/><inertia ixx="100" ixy="0" ixz="0" iyy="100" iyz="0" izz="100"/></inertial>
  </link>
  <link name="hitch"/>
  <joint name="hitch_joint" type="fixed"><parent link="chassis"/><child link="hitch"/><origin xyz="-0.7 0 -0.1"/></joint>
</robot>
