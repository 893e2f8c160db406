# yaml-language-server: $schema=../schemas/task.schema.json
#
# MoveIt Task Constructor's Python demo "merger.py" (demo/scripts) on the Panda: from
# the current state, close the hand and move the arm to "extended" at the same time:
# a merger plans both motions (joint interpolation) from the same state and merges
# them into one trajectory of both groups.
# Deviations: the current state is "ready" with the hand "open", so that closing the
# hand is a motion (the demo plans from whatever state the robot is in).
# Resolved interfaces: GEN FW (both children FW).
task: merger
robot: panda
start: [ready, open]
planners:
  joint_interpolation: {joint_interpolation: {}}
stages:
  - current_state: current state

  - merger: move hand and arm
    stages:
      - move_to: close hand
        planner: joint_interpolation
        group: hand
        goal: close
      - move_to: move arm to extended
        planner: joint_interpolation
        group: panda_arm
        goal: extended
