<?xml version="1.0"?>
<robot name="slider">
  <link name="base"/>
  <link name="table"/>
  <joint name="glide" type="planar">
    <parent link="base"/>
    <child link="table"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
  </joint>
</robot>
