<?xml version="1.0"?>
<robot name="bad">
  <link name="base"/>
  <link name="arm"/>
  <joint name="j" type="revolute">
    <parent link="torso"/><child link="arm"/>
    <limit lower="0" upper="1"/>
  </joint>
</robot>
