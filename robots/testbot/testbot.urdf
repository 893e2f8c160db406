<?xml version="1.0"?>
<!-- taskc's test robot: a 3-joint arm (yaw, pitch, pitch) with a 1-joint parallel gripper.
     Primitive geometry only, so tests load it in milliseconds. -->
<robot name="testbot">
  <link name="world"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
  </joint>
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.08" length="0.1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.08" length="0.1"/></geometry>
    </visual>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="2.0" effort="50"/>
  </joint>
  <link name="link1">
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.1"/>
      <geometry><cylinder radius="0.04" length="0.2"/></geometry>
    </visual>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="1.8" velocity="2.0" effort="50"/>
  </joint>
  <link name="link2">
    <collision>
      <origin xyz="0 0 0.15"/>
      <geometry><box size="0.06 0.06 0.3"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.15"/>
      <geometry><box size="0.06 0.06 0.3"/></geometry>
    </visual>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0.3"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="2.4" velocity="2.5" effort="30"/>
  </joint>
  <link name="link3">
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry><box size="0.05 0.05 0.2"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.1"/>
      <geometry><box size="0.05 0.05 0.2"/></geometry>
    </visual>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="link3"/>
    <child link="flange"/>
    <origin xyz="0 0 0.2"/>
  </joint>
  <link name="flange"/>
  <joint name="palm_joint" type="fixed">
    <parent link="flange"/>
    <child link="palm"/>
  </joint>
  <link name="palm">
    <collision>
      <origin xyz="0 0 0.01"/>
      <geometry><box size="0.04 0.12 0.02"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.01"/>
      <geometry><box size="0.04 0.12 0.02"/></geometry>
    </visual>
  </link>
  <joint name="finger_joint" type="prismatic">
    <parent link="palm"/>
    <child link="left_finger"/>
    <origin xyz="0 0 0.02"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.04" velocity="0.1" effort="20"/>
  </joint>
  <link name="left_finger">
    <collision>
      <origin xyz="0 0.005 0.03"/>
      <geometry><box size="0.02 0.01 0.06"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0.005 0.03"/>
      <geometry><box size="0.02 0.01 0.06"/></geometry>
    </visual>
  </link>
  <joint name="finger_joint_mimic" type="prismatic">
    <parent link="palm"/>
    <child link="right_finger"/>
    <origin xyz="0 0 0.02"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.04" velocity="0.1" effort="20"/>
    <mimic joint="finger_joint"/>
  </joint>
  <link name="right_finger">
    <collision>
      <origin xyz="0 -0.005 0.03"/>
      <geometry><box size="0.02 0.01 0.06"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.005 0.03"/>
      <geometry><box size="0.02 0.01 0.06"/></geometry>
    </visual>
  </link>
  <joint name="tcp_joint" type="fixed">
    <parent link="flange"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.07"/>
  </joint>
  <link name="tcp"/>
</robot>
