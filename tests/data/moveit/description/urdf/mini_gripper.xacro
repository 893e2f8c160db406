<?xml version="1.0"?>
<!-- A two-finger parallel gripper: one prismatic finger joint, the other finger mimics it. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="palm_height" value="0.03"/>
  <xacro:property name="finger_length" value="0.05"/>

  <xacro:macro name="mini_finger" params="side sign">
    <link name="${side}_finger">
      <collision>
        <origin xyz="0 ${sign * 0.005} ${finger_length / 2}"/>
        <geometry><box size="0.02 0.01 ${finger_length}"/></geometry>
      </collision>
      <visual>
        <origin xyz="0 ${sign * 0.005} ${finger_length / 2}"/>
        <geometry><box size="0.02 0.01 ${finger_length}"/></geometry>
      </visual>
    </link>
  </xacro:macro>

  <xacro:macro name="mini_gripper" params="parent max_opening">
    <joint name="palm_joint" type="fixed">
      <parent link="${parent}"/>
      <child link="palm"/>
    </joint>
    <link name="palm">
      <collision>
        <origin xyz="0 0 ${palm_height / 2}"/>
        <geometry><box size="0.04 0.12 ${palm_height}"/></geometry>
      </collision>
      <visual>
        <origin xyz="0 0 ${palm_height / 2}"/>
        <geometry><box size="0.04 0.12 ${palm_height}"/></geometry>
      </visual>
    </link>
    <xacro:mini_finger side="left" sign="1"/>
    <xacro:mini_finger side="right" sign="-1"/>
    <joint name="finger_joint" type="prismatic">
      <parent link="palm"/>
      <child link="left_finger"/>
      <origin xyz="0 0 ${palm_height}"/>
      <axis xyz="0 1 0"/>
      <limit lower="0.0" upper="${max_opening}" velocity="0.1" effort="20"/>
    </joint>
    <joint name="finger_joint_mimic" type="prismatic">
      <parent link="palm"/>
      <child link="right_finger"/>
      <origin xyz="0 0 ${palm_height}"/>
      <axis xyz="0 -1 0"/>
      <limit lower="0.0" upper="${max_opening}" velocity="0.1" effort="20"/>
      <mimic joint="finger_joint"/>
    </joint>
    <joint name="tcp_joint" type="fixed">
      <parent link="palm"/>
      <child link="tcp"/>
      <origin xyz="0 0 ${palm_height + finger_length - 0.01}"/>
    </joint>
    <link name="tcp"/>
  </xacro:macro>
</robot>
