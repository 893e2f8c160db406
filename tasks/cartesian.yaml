# yaml-language-server: $schema=../schemas/task.schema.json
#
# MoveIt Task Constructor's "cartesian" demo (demo/src/cartesian.cpp, master branch)
# on the Panda: from "ready", move the hand 0.2 m along world x, 0.3 m along -y,
# turn it 45° about world z, offset two joints, open the gripper, and connect back to
# the initial state with both arm and hand (joint interpolation, merged).
# Deviations: the task property eef=hand is left out (no stage here reads it).
# The ros2 branch drops "open gripper" and connects the arm only; this port
# follows master.
# Resolved interfaces: GEN FW FW FW FW FW CONN GEN.
task: Cartesian Path
robot: panda
start: ready
properties:
  group: panda_arm
planners:
  cartesian: {cartesian: {}}                # CartesianPath with its defaults
  joint_interpolation: {joint_interpolation: {}}
stages:
  - fixed_state: initial state
    state: ready

  - move_relative: x +0.2
    planner: cartesian
    direction: {frame: world, linear: [0.2, 0, 0]}

  - move_relative: y -0.3
    planner: cartesian
    direction: {frame: world, linear: [0, -0.3, 0]}

  - move_relative: rz +45°
    planner: cartesian
    direction: {frame: world, angular: [0, 0, 0.7853981633974483]}   # pi / 4

  - move_relative: joint offset
    planner: cartesian
    direction:
      joints: {panda_joint1: 0.5235987755982988, panda_joint3: -0.5235987755982988}  # ±pi / 6

  - move_to: open gripper
    planner: joint_interpolation
    group: hand
    goal: open

  - connect: connect
    planners: {panda_arm: joint_interpolation, hand: joint_interpolation}

  - fixed_state: final state
    state: ready
