<?xml version="1.0"?>
<!-- A small robot for the URDF reader's tests: a base, a fixed sensor merged into it, a
     revolute leg turned by an rpy origin (its X axis lands on the root's Y), a continuous
     wheel, and box, sphere, cylinder and mesh (cube.stl, ASCII) collision geometry. -->
<robot name="two">
  <link name="base">
    <inertial><origin xyz="0 0 0.1"/><mass value="4"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <collision><geometry><box size="0.4 0.3 0.2"/></geometry></collision>
  </link>
  <link name="sensor">
    <inertial><origin xyz="0.1 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0.25 0 0"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="sensor_fixed" type="fixed">
    <parent link="base"/><child link="sensor"/><origin xyz="0.2 0 0.1"/>
  </joint>
  <link name="leg">
    <inertial><origin xyz="0 0 -0.2"/><mass value="2"/>
      <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 -0.2"/><geometry><cylinder radius="0.05" length="0.4"/></geometry></collision>
  </link>
  <joint name="hip" type="revolute">
    <parent link="base"/><child link="leg"/>
    <origin xyz="0 0.1 -0.1" rpy="0 0 1.5707963267948966"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="0.5" effort="30" velocity="5"/>
    <dynamics damping="0.2"/>
  </joint>
  <link name="wheel">
    <inertial><mass value="0.5"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.003"/></inertial>
    <collision><geometry><mesh filename="cube.stl" scale="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="spin" type="continuous">
    <parent link="leg"/><child link="wheel"/><origin xyz="0 0 -0.4"/><axis xyz="0 0 1"/>
  </joint>
</robot>
