# yaml-language-server: $schema=../schemas/task.schema.json
#
# MoveIt Task Constructor's Python demo "fallbacks.py" (demo/scripts) on the Panda:
# move the arm from the current state to "extended", first with the Cartesian
# planner and, only if that finds nothing, by joint interpolation.
# Deviations: the current state is "ready" (the demo's robot starts there).
# Resolved interfaces: GEN FW (both children FW).
task: fallbacks
robot: panda
start: ready
properties:
  group: panda_arm
planners:
  cartesian: {cartesian: {}}
  joint_interpolation: {joint_interpolation: {}}
stages:
  - current_state: current state

  - fallbacks: move to extended
    stages:
      - move_to: Cartesian path to extended
        planner: cartesian
        goal: extended
      - move_to: joint-space path to extended
        planner: joint_interpolation
        goal: extended
