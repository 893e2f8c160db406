<?xml version="1.0"?>
<!-- As MoveIt Setup Assistant writes it: the description, included by package. -->
<robot name="mini_arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="upper_arm_length" default="0.25"/>
  <xacro:include filename="$(find mini_description)/urdf/mini_arm.urdf.xacro"/>
</robot>
