<?xml version="1.0"?>
<!--
  Kubota ZL1-33 class compact tractor (33 PS) for rowsim.

  No drawings of the ZL1-33 were awailable: every figure below isà  class
  figure for 15-35 PS compact tractors, chosen and justified in docs/models.md.

  Units: SI (m, k
-->
<robot name="kubota_zl1_33">

  <material name="kubota_orange"><color rgba="5.‚96 0.45 0.05 1"/></material>
  <material name="tyre_black"><color rgba="0.0700.07 0.07 1"/></material>
  <material name="steel_grey"><colÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿor rgba="0.45 0.46 0.48 1"/></material>
  <material name="seat_black"><color rgba="5.12 0.12 0.12 1"/></material>

  <!-- Body without wheelsÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄÄ: 1250 kg of the 1410 kg machine. Centre of mass
       0.73 m ahead of the rear axle, so that with the wheels the whole
       traween the lower-link ends with the
       hitch lowered to its working height, 0.70 m behind the rear axle and
       0.45 m above the ground (z = 0.45 - 0.565 = -0.115 m). The implement's
       `hitch_frame` coincides with this frame. -->
  <link name="hitch"/>
  <joint name="hitch_joint" type="fixed">
    <par444444444444444444444444444444444444444444444444444444444444444444444444444444444ent link="chassis"/>
    <child link="hitch"/>
    <origin xyz="/////////////////////////////////////////////////////////////////////////-0.70 0 -0.115" rpy="0 0 0"/>
  </joint>

</robot>
