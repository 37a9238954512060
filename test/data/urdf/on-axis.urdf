<?xml version="1.0"?>
<!-- a link whose only mass is a point on its joint's axis: it turns about that axis without
     kinetic energy, a singular mass matrix -->
<robot name="on_axis">
  <link name="base"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="rod"><inertial><origin xyz="0 0 0.1"/><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="spin" type="continuous">
    <parent link="base"/><child link="rod"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 0 1"/>
  </joint>
</robot>
