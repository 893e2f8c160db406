# yaml-language-server: $schema=../schemas/task.schema.json
#
# MoveIt Task Constructor's Python demo "multi_planner.py" (demo/scripts) on the Panda:
# a MultiPlanner that tries Pilz's PTP first and OMPL's RRTConnect second, used by the
# two MoveTo of an Alternatives container with the goals of alternatives.py. Goal 1 is
# reached by PTP (a synchronized joint motion with a trapezoidal velocity profile);
# goal 2 sets panda_joint1 = -3.0, outside the Panda's limits [-2.8973, 2.8973], so, as
# upstream, that alternative fails ("Waypoint is out of bounds") and `taskc validate`
# warns about it: 1 solution and 1 failure.
# Deviations: the current state is "ready" (the demo's robot starts there).
# Resolved interfaces: GEN FW (both children FW).
task: multi planner
robot: panda
start: ready
planners:
  pilz: {ptp: {}}                           # PipelinePlanner("pilz_industrial_motion_planner", "PTP")
  ompl: {ompl: RRTConnect}                  # PipelinePlanner() with RRTConnectkConfigDefault
  multi: {multi: [pilz, ompl]}              # MultiPlanner: the first that succeeds
stages:
  - current_state: current state

  - alternatives: Alternatives
    stages:
      - move_to: move to goal 1
        planner: multi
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
        planner: multi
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
