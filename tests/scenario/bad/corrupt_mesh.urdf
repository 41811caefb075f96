<?xml version="1.0"?>
<!-- A tractor whose only visual mesh is not a mesh. -->
<robot name="corrupt_mesh">
  <link name="chassis">
    <inertial>
      <mass value="100"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <visual>
      <geometry><mesh filename="corrupt_mesh.obj"/></geometry>
    </visual>
  </link>
</robot>
