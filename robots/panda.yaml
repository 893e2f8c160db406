# Franka Emika Panda with its hand. The SRDF of example-robot-data gives the groups
# 'arm' (the 7 arm joints), 'hand' (panda_finger_joint1; panda_finger_joint2 mimics it)
# and 'arm_and_hand', the state 'default' and the disabled collision pairs. This file
# adds what it lacks, under panda_moveit_config's names.
name: panda
description: Franka Emika Panda, 7-DoF arm with a parallel-jaw hand (example-robot-data)
urdf: {package: example-robot-data, path: robots/panda_description/urdf/panda.urdf}
srdf: {package: example-robot-data, path: robots/panda_description/srdf/panda.srdf}
# Not its end_effector: that one's group is the arm itself (mounted on panda_hand_tcp);
# the hand end effector is below.
from_srdf: [groups, named_states, passive_joints, disabled_collisions]
groups:
  # The SRDF's 'arm' as a chain: its tip panda_link8 is the default IK frame.
  panda_arm: {chain: {base: panda_link0, tip: panda_link8}}
end_effectors:
  hand: {group: hand, parent_link: panda_link8, parent_group: panda_arm}
named_states:
  panda_arm:
    ready: {panda_joint1: 0.0, panda_joint2: -0.785, panda_joint3: 0.0, panda_joint4: -2.356,
            panda_joint5: 0.0, panda_joint6: 1.571, panda_joint7: 0.785}
    # panda_moveit_config's 'extended' has panda_joint4 = 0, outside the URDF's upper
    # limit (-0.0698); here it is clamped to the limit.
    extended: {panda_joint1: 0.0, panda_joint2: 0.0, panda_joint3: 0.0, panda_joint4: -0.0698,
               panda_joint5: 0.0, panda_joint6: 1.571, panda_joint7: 0.785}
    transport: {panda_joint1: 0.0, panda_joint2: -0.5599, panda_joint3: 0.0, panda_joint4: -2.97,
                panda_joint5: 0.0, panda_joint6: 0.0, panda_joint7: 0.785}
  hand:
    open: {panda_finger_joint1: 0.035}
    close: {panda_finger_joint1: 0.0}
tool_frames:
  # The hand's tool centre point, as panda_hand_tcp but fixed to the arm's flange.
  tcp: {parent: panda_link8, xyz: [0.0, 0.0, 0.1034], rpy: [0.0, 0.0, -0.785398163]}
acceleration_limits:   # Franka datasheet, rad/s²; fingers m/s²
  panda_joint1: 15.0
  panda_joint2: 7.5
  panda_joint3: 10.0
  panda_joint4: 12.5
  panda_joint5: 15.0
  panda_joint6: 20.0
  panda_joint7: 20.0
  panda_finger_joint1: 1.0
