# yaml-language-server: $schema=../schemas/task.schema.json
#
# A merger inside a longer task: close the hand while the arm moves to "extended"
# (one merged motion), then move the whole arm to "ready" from wherever the merged
# motion ended. MTC's Merger hands on a state that combines every child's end joint
# values (the hand closed AND the arm extended), so the third motion starts there;
# the merged motion is timed and collision-checked like any other.
# Resolved interfaces: GEN FW FW (the merger's children FW).
task: merger then move on
robot: panda
start: [ready, open]
planners:
  joint_interpolation: {joint_interpolation: {}}
stages:
  - current_state: current state

  - merger: close hand while extending the arm
    stages:
      - move_to: close hand
        planner: joint_interpolation
        group: hand
        goal: close
      - move_to: move arm to extended
        planner: joint_interpolation
        group: panda_arm
        goal: extended

  - move_to: move arm to ready
    planner: joint_interpolation
    group: panda_arm
    goal: ready
