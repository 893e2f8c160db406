# expect: 11:9: start[0]: unknown named state 'readdy' (did you mean 'ready'?)
# expect: 19:11: stages[1].goal: named state 'ready' belongs to group 'panda_arm', not 'hand'
# expect: 23:35: stages[2].goal.joints.panda_jiont1: unknown joint 'panda_jiont1' (did you mean 'panda_joint1'?)
# (a goal outside the joint limits is a warning, not an error: tests/compiler/test_checks.py)
# expect: 23:81: stages[2].goal.joints.panda_finger_joint1: joint 'panda_finger_joint1' is not part of group 'panda_arm'
# expect: 27:40: stages[3].direction.joints.panda_joint2: delta 4 of panda_joint2 exceeds its range [-1.7628, 1.7628]
# expect: 27:66: stages[3].direction.joints.panda_finger_joint2: joint 'panda_finger_joint2' mimics 'panda_finger_joint1'; set 'panda_finger_joint1' instead
# named states and joints: unknown names, another group's state, joint limits
task: t
robot: panda
start: [readdy, open]
planners:
  p: {ompl: RRTConnect}
stages:
  - current_state: start
  - move_to: open hand
    planner: p
    group: hand
    goal: ready
  - move_to: joints
    planner: p
    group: panda_arm
    goal: {joints: {panda_jiont1: 0.5, panda_joint4: -0.5, panda_finger_joint1: 0.01}}
  - move_relative: offset
    planner: p
    group: panda_arm
    direction: {joints: {panda_joint2: 4.0, panda_finger_joint2: 0.01}}
