# yaml-language-server: $schema=../schemas/task.schema.json
#
# MoveIt Task Constructor's Python demo "compute_ik.py" (demo/scripts) on the Panda:
# generate a pose 0.2 m along the current hand frame's z axis (panda_link8), solve up
# to 4 IK solutions for it, and connect the current state to each with the sampling
# planner.
# Deviations: the current state is "ready" (the demo's robot starts there).
# Resolved interfaces: GEN CONN GEN.
task: compute IK
robot: panda
start: ready
planners:
  sampling: {ompl: RRTConnect}              # PipelinePlanner() with the default OMPL planner
stages:
  - current_state: current state

  - connect: connect
    planners: {panda_arm: sampling}

  - compute_ik: compute IK
    group: panda_arm
    ik_frame: panda_link8
    max_ik_solutions: 4
    stage:
      generate_pose: cartesian pose
      pose: {frame: panda_link8, xyz: [0, 0, 0.2]}
      monitor: current state
