<?xml version="1.0"?>
<robot name="cut">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm