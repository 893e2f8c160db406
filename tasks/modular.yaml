# yaml-language-server: $schema=../schemas/task.schema.json
#
# MoveIt Task Constructor's "modular" demo (demo/src/modular.cpp) on the Panda: one
# reusable serial container (createModule: x +0.2, y -0.3, rz +45° with the Cartesian
# planner, then back to "ready" by joint interpolation), instantiated five times after
# the current state.
# Deviations: none. Each module's group comes from its container's properties, as the
# demo's SerialContainer sets group=panda_arm. MTC names all five instances
# "Cartesian Path"; here they are numbered so that every stage path is unique.
# Resolved interfaces: GEN [FW FW FW FW] ×5.
task: Reusable Containers
robot: panda
start: ready
planners:
  cartesian: {cartesian: {}}                # CartesianPath with its defaults
  joint_interpolation: {joint_interpolation: {}}
templates:
  cartesian path:                           # createModule("panda_arm")
    serial: Cartesian Path
    properties:
      group: panda_arm
    stages:
      - move_relative: x +0.2
        planner: cartesian
        direction: {frame: world, linear: [0.2, 0, 0]}
      - move_relative: y -0.3
        planner: cartesian
        direction: {frame: world, linear: [0, -0.3, 0]}
      - move_relative: rz +45°
        planner: cartesian
        direction: {frame: world, angular: [0, 0, 0.7853981633974483]}   # pi / 4
      - move_to: moveTo ready
        planner: joint_interpolation
        goal: ready
stages:
  - current_state: current
  - use: cartesian path
    name: Cartesian Path 1
  - use: cartesian path
    name: Cartesian Path 2
  - use: cartesian path
    name: Cartesian Path 3
  - use: cartesian path
    name: Cartesian Path 4
  - use: cartesian path
    name: Cartesian Path 5
