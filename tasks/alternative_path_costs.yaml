# yaml-language-server: $schema=../schemas/task.schema.json
#
# MoveIt Task Constructor's "alternative_path_costs" demo
# (demo/src/alternative_path_costs.cpp) on the Panda: connect "extended" to "ready"
# with five alternative connect stages that plan with the same sampling planner but
# rate their path with different cost terms (joint path length, trajectory duration,
# hand and elbow motion, hand rotation); plan(0) keeps them all, ranked by cost.
# Deviations: none.
# Resolved interfaces: GEN CONN GEN (every alternative CONN).
task: alternative path costs
robot: panda
start: extended
planners:
  sampling: {ompl: RRTConnect}              # PipelinePlanner() with the default OMPL planner
max_solutions: 0
stages:
  - fixed_state: start
    state: extended

  - alternatives: connect
    stages:
      - connect: path length
        planners: {panda_arm: sampling}
        cost: path_length
      - connect: trajectory duration
        planners: {panda_arm: sampling}
        cost: trajectory_duration
      - connect: eef motion
        planners: {panda_arm: sampling}
        cost: {link_motion: panda_hand}
      - connect: elbow motion
        planners: {panda_arm: sampling}
        cost: {link_motion: panda_link4}
      - connect: eef rotation
        planners: {panda_arm: sampling}
        cost: {link_rotation: panda_hand}

  - fixed_state: goal
    state: ready
