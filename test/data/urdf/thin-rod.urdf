<?xml version="1.0"?>
<!-- a thin rod along (1, 1, 0)/sqrt(2): I = k (1 - u u^T), k = 0.01, no moment about its length -->
<robot name="thin_rod">
  <link name="base"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="rod"><inertial><mass value="1"/><inertia ixx="0.005" ixy="-0.005" ixz="0" iyy="0.005" iyz="0" izz="0.01"/></inertial></link>
  <joint name="turn" type="continuous">
    <parent link="base"/><child link="rod"/><axis xyz="0 0 1"/>
  </joint>
</robot>
