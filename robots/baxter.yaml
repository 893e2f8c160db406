# Rethink Baxter with electric grippers; names follow baxter_moveit_config.
name: baxter
description: Rethink Robotics Baxter, two 7-DoF arms with electric parallel grippers
urdf: {package: example-robot-data, path: robots/baxter_description/urdf/baxter.urdf}
srdf: {package: example-robot-data, path: robots/baxter_description/srdf/baxter_manipulation.srdf}
# Its groups and states name joints "baxter/left_s0", ..., not this URDF's: take only the pairs.
from_srdf: [disabled_collisions, passive_joints]
groups:
  left_arm: {chain: {base: torso, tip: left_gripper}}
  right_arm: {chain: {base: torso, tip: right_gripper}}
  both_arms: {subgroups: [left_arm, right_arm]}
  left_hand: {joints: [l_gripper_l_finger_joint]}    # l_gripper_r_finger_joint mimics it
  right_hand: {joints: [r_gripper_l_finger_joint]}   # r_gripper_r_finger_joint mimics it
  both_hands: {subgroups: [left_hand, right_hand]}
end_effectors:
  left_gripper: {group: left_hand, parent_link: left_hand_link, parent_group: left_arm}
  right_gripper: {group: right_hand, parent_link: right_hand_link, parent_group: right_arm}
passive_joints: [head_pan]   # in the state, moved by no group
named_states:
  left_arm:
    left_neutral: {left_s0: 0.0, left_s1: -0.55, left_e0: 0.0, left_e1: 0.75,
                   left_w0: 0.0, left_w1: 1.26, left_w2: 0.0}
  right_arm:
    right_neutral: {right_s0: 0.0, right_s1: -0.55, right_e0: 0.0, right_e1: 0.75,
                    right_w0: 0.0, right_w1: 1.26, right_w2: 0.0}
  both_arms:
    neutral: {left_s0: 0.0, left_s1: -0.55, left_e0: 0.0, left_e1: 0.75,
              left_w0: 0.0, left_w1: 1.26, left_w2: 0.0,
              right_s0: 0.0, right_s1: -0.55, right_e0: 0.0, right_e1: 0.75,
              right_w0: 0.0, right_w1: 1.26, right_w2: 0.0}
  left_hand:
    left_open: {l_gripper_l_finger_joint: 0.020833}
    left_close: {l_gripper_l_finger_joint: 0.0}
  right_hand:
    right_open: {r_gripper_l_finger_joint: 0.020833}
    right_close: {r_gripper_l_finger_joint: 0.0}
  both_hands:
    open: {l_gripper_l_finger_joint: 0.020833, r_gripper_l_finger_joint: 0.020833}
    close: {l_gripper_l_finger_joint: 0.0, r_gripper_l_finger_joint: 0.0}
# The URDF gives no acceleration limits; conservative values for planning.
default_acceleration_limit: 4.0
acceleration_limits: {l_gripper_l_finger_joint: 0.5, r_gripper_l_finger_joint: 0.5}
