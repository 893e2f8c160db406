# yaml-language-server: $schema=../schemas/task.schema.json
#
# MoveIt Task Constructor's Python demo "alternatives.py" (demo/scripts) on the Panda:
# from the current state, two alternative joint-space goals for the arm, each
# reached by joint interpolation; both solutions are offered, ranked by path length.
# Goal 2 sets panda_joint1 = -3.0, outside the Panda's limits [-2.8973, 2.8973]: as in
# MTC, `taskc validate` warns about it (`--strict` makes it an error) and the stage fails
# when planned ("Waypoint is out of bounds"), so the task has 1 solution and 1 failure.
# Deviations: the current state is "ready" (the demo's robot starts there).
# Resolved interfaces: GEN FW (both children FW).
task: alternatives
robot: panda
start: ready
planners:
  joint_interpolation: {joint_interpolation: {}}
stages:
  - current_state: current state

  - alternatives: Alternatives
    stages:
      - move_to: move to goal 1
        planner: joint_interpolation
        group: panda_arm
        goal:
          joints:
            panda_joint1: 1.0
            panda_joint2: -1.0
            panda_joint3: 0.0
            panda_joint4: -2.5
            panda_joint5: 1.0
            panda_joint6: 1.0
            panda_joint7: 1.0
      - move_to: move to goal 2
        planner: joint_interpolation
        group: panda_arm
        goal:
          joints:
            panda_joint1: -3.0                    # outside the limits: this goal fails
            panda_joint2: -1.0
            panda_joint3: 0.0
            panda_joint4: -2.0
            panda_joint5: 1.0
            panda_joint6: 2.0
            panda_joint7: 0.5
