# UR5 with taskc's own two-finger parallel gripper; names follow ur5_moveit_config.
name: ur5
description: Universal Robots UR5, 6-DoF arm with a simple two-finger parallel gripper
urdf: ur5/ur5_gripper.urdf
srdf: {package: example-robot-data, path: robots/ur_description/srdf/ur5.srdf}
groups:
  manipulator: {chain: {base: base_link, tip: tool0}}
  gripper: {joints: [gripper_finger_joint]}   # gripper_finger_joint_mimic follows it
end_effectors:
  gripper: {group: gripper, parent_link: tool0, parent_group: manipulator}
named_states:
  manipulator:
    home: {shoulder_pan_joint: 0.0, shoulder_lift_joint: 0.0, elbow_joint: 0.0,
           wrist_1_joint: 0.0, wrist_2_joint: 0.0, wrist_3_joint: 0.0}
    up: {shoulder_pan_joint: 0.0, shoulder_lift_joint: -1.5707, elbow_joint: 0.0,
         wrist_1_joint: -1.5707, wrist_2_joint: 0.0, wrist_3_joint: 0.0}
  gripper:
    open: {gripper_finger_joint: 0.045}
    close: {gripper_finger_joint: 0.0}
tool_frames:
  tcp: {parent: tool0, xyz: [0.0, 0.0, 0.1]}   # same place as the URDF's gripper_tcp
# The URDF gives no acceleration limits; these are conservative values for planning.
acceleration_limits:
  shoulder_pan_joint: 5.0
  shoulder_lift_joint: 5.0
  elbow_joint: 5.0
  wrist_1_joint: 8.0
  wrist_2_joint: 8.0
  wrist_3_joint: 8.0
  gripper_finger_joint: 0.5
disabled_collisions:   # the gripper's pairs (the SRDF has the arm's)
  - [wrist_3_link, gripper_base]
  - [wrist_2_link, gripper_base]
  - [ee_link, gripper_base]
  - [gripper_base, gripper_left_finger]
  - [gripper_base, gripper_right_finger]
  - [gripper_left_finger, gripper_right_finger]
  - [wrist_3_link, gripper_left_finger]
  - [wrist_3_link, gripper_right_finger]
