# yaml-language-server: $schema=../schemas/task.schema.json
#
# MoveIt Task Constructor's Python demo "cartesian.py" (demo/scripts, master branch) on
# the Panda: a Cartesian planner whose motions keep panda_hand below 0.1 m/s
# (max_cartesian_speed, cartesian_speed_limited_link: MoveIt's
# limitMaxCartesianLinkSpeed), and joint interpolation. From the current state, move
# the hand 0.2 m along world x, 0.3 m along -y, turn it 45° about world z, offset two
# joints, then move back to "ready" in joint space.
# The solution file records the limit on each Cartesian segment; `taskc check`
# verifies that panda_hand never moves faster.
# Deviations: the current state is "ready" (the demo's robot starts there).
# Resolved interfaces: GEN FW FW FW FW FW.
task: cartesian speed
robot: panda
start: ready
properties:
  group: panda_arm
planners:
  cartesian:
    cartesian: {max_cartesian_speed: 0.1, cartesian_speed_limited_link: panda_hand}
  joint_interpolation: {joint_interpolation: {}}
stages:
  - current_state: current state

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

  - move_to: moveTo ready
    planner: joint_interpolation
    goal: ready
