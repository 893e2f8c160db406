<?xml version="1.0"?>
<!-- The mini arm: yaw, shoulder, elbow, wrist pitch and wrist roll, a passive sensor
     pan joint on the base, and the mini gripper. Primitive geometry only. -->
<robot name="mini_arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="upper_arm_length" default="0.25"/>
  <xacro:arg name="max_opening" default="0.04"/>
  <xacro:property name="upper_arm" value="$(arg upper_arm_length)"/>
  <xacro:property name="forearm" value="0.2"/>
  <xacro:include filename="mini_gripper.xacro"/>

  <xacro:macro name="box_link" params="name size z">
    <link name="${name}">
      <collision>
        <origin xyz="0 0 ${z}"/>
        <geometry><box size="${size}"/></geometry>
      </collision>
      <visual>
        <origin xyz="0 0 ${z}"/>
        <geometry><box size="${size}"/></geometry>
      </visual>
    </link>
  </xacro:macro>

  <xacro:macro name="revolute" params="name parent child z axis lower upper velocity">
    <joint name="${name}" type="revolute">
      <parent link="${parent}"/>
      <child link="${child}"/>
      <origin xyz="0 0 ${z}"/>
      <axis xyz="${axis}"/>
      <limit lower="${lower}" upper="${upper}" velocity="${velocity}" effort="30"/>
    </joint>
  </xacro:macro>

  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.07" length="0.1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.07" length="0.1"/></geometry>
    </visual>
  </link>

  <joint name="sensor_pan" type="revolute">
    <parent link="base_link"/>
    <child link="sensor"/>
    <origin xyz="-0.1 0 0.05"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0" upper="1.0" velocity="1.0" effort="5"/>
  </joint>
  <xacro:box_link name="sensor" size="0.03 0.05 0.03" z="0"/>

  <xacro:revolute name="joint1" parent="base_link" child="link1" z="0.1" axis="0 0 1"
                  lower="-2.9" upper="2.9" velocity="2.0"/>
  <link name="link1">
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.04" length="0.1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.04" length="0.1"/></geometry>
    </visual>
  </link>
  <xacro:revolute name="joint2" parent="link1" child="link2" z="0.1" axis="0 1 0"
                  lower="-1.8" upper="1.8" velocity="2.0"/>
  <xacro:box_link name="link2" size="0.05 0.05 ${upper_arm}" z="${upper_arm / 2}"/>
  <xacro:revolute name="joint3" parent="link2" child="link3" z="${upper_arm}" axis="0 1 0"
                  lower="-2.5" upper="2.5" velocity="2.5"/>
  <xacro:box_link name="link3" size="0.04 0.04 ${forearm}" z="${forearm / 2}"/>
  <xacro:revolute name="joint4" parent="link3" child="link4" z="${forearm}" axis="0 1 0"
                  lower="-2.0" upper="2.0" velocity="3.0"/>
  <xacro:box_link name="link4" size="0.04 0.04 0.06" z="0.03"/>
  <xacro:revolute name="joint5" parent="link4" child="link5" z="0.06" axis="0 0 1"
                  lower="-3.1" upper="3.1" velocity="3.0"/>
  <link name="link5">
    <collision>
      <origin xyz="0 0 0.01"/>
      <geometry><cylinder radius="0.03" length="0.02"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.01"/>
      <geometry><cylinder radius="0.03" length="0.02"/></geometry>
    </visual>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="link5"/>
    <child link="flange"/>
    <origin xyz="0 0 0.02"/>
  </joint>
  <link name="flange"/>

  <xacro:mini_gripper parent="flange" max_opening="$(arg max_opening)"/>
</robot>
