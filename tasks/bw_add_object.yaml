# yaml-language-server: $schema=../schemas/task.schema.json
#
# MoveIt Task Constructor's test "rostest_mps.py::test_bw_add_object" (core/python/test)
# on the Panda: a motion, then a scene edit that adds "block", then the current state,
# all planned backward from the current state. Adding an object backward removes it
# before: the solution starts in a scene without "block" (only "box"), moves, and then
# the edit adds "block" where the hand started (so the start state would collide with it).
# Deviations: the Panda instead of the UR5 "manipulator" group, a Cartesian move of the
# hand 0.2 m up instead of a joint offset, and the block placed where the hand starts,
# so that a start scene that wrongly keeps the block fails the check.
# Resolved interfaces: BW BW GEN.
task: bw add object
robot: panda
start: ready
scene:
  objects:
    box: {box: [0.1, 0.1, 0.1], pose: {xyz: [-0.4, 0.4, 0.3]}}
    block: {box: [0.05, 0.05, 0.05], pose: {xyz: [0.307, 0.0, 0.4]}}
planners:
  cartesian: {cartesian: {}}
stages:
  - move_relative: move
    planner: cartesian
    group: panda_arm
    direction: {frame: world, linear: [0, 0, 0.2]}

  - modify_scene: add block
    add:
      block: {box: [0.05, 0.05, 0.05], pose: {xyz: [0.307, 0.0, 0.4]}}

  - current_state: current
