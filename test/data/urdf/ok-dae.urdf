<?xml version="1.0"?>
<!-- A link whose collision geometry is a Collada mesh (test/data/mesh/box.dae), scaled and
     moved by the URDF: its box is [0.96, 1] x [-0.06, 0] x [1, 1.04] (test/test_mesh.c). -->
<robot name="dae">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision>
      <origin xyz="0 0 1" rpy="0 0 0"/>
      <geometry><mesh filename="../mesh/box.dae" scale="1 1 2"/></geometry>
    </collision>
  </link>
</robot>
