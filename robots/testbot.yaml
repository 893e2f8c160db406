# taskc's tiny test robot: 3 revolute joints and a 1-joint gripper, primitive geometry.
name: testbot
description: 3-joint test arm with a 1-joint parallel gripper, primitive geometry (fast tests)
urdf: testbot/testbot.urdf
groups:
  arm: {chain: {base: base_link, tip: flange}}
  gripper: {joints: [finger_joint]}   # finger_joint_mimic follows it
  arm_gripper: {subgroups: [arm, gripper]}
end_effectors:
  gripper: {group: gripper, parent_link: flange, parent_group: arm}
named_states:
  arm:
    home: {joint1: 0.0, joint2: 0.0, joint3: 0.0}
    bent: {joint1: 0.0, joint2: 0.5, joint3: 1.0}
    side: {joint1: 1.57, joint2: 0.5, joint3: 1.0}
  gripper:
    open: {finger_joint: 0.04}
    close: {finger_joint: 0.0}
tool_frames:
  grasp: {parent: flange, xyz: [0.0, 0.0, 0.05]}
acceleration_limits: {joint1: 5.0, joint2: 5.0, joint3: 8.0, finger_joint: 0.5}
disabled_collisions:
  - [base_link, link1]
  - [link1, link2]
  - [link2, link3]
  - [link3, palm]
  - [palm, left_finger]
  - [palm, right_finger]
  - [left_finger, right_finger]
