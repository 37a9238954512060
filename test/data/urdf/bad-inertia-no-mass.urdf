<?xml version="1.0"?>
<!-- A link with an inertia but no mass: refused (tn_model_finish); the fuzzer found it accepted, with infinite accelerations. -->
<robot name="inertia-no-mass">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="arm"><inertial><mass value="0"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="tilted" type="revolute">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 1 1"/>
    <limit lower="0" upper="1"/>
  </joint>
</robot>
