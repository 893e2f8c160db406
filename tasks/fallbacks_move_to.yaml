# yaml-language-server: $schema=../schemas/task.schema.json
#
# MoveIt Task Constructor's "fallbacks_move_to" demo (demo/src/fallbacks_move_to.cpp)
# on the Panda: from each of three initial states, move the arm to "ready" with
# panda_joint1 = +tau/8, trying a Cartesian path first, then a point-to-point joint
# motion, then RRTConnect. Each initial state is one job of the fallbacks container
# (PROPAGATE_FORWARDS): it falls through to the first child that succeeds.
#   close to target state in workspace              -> the Cartesian path succeeds;
#   directly reachable without collision            -> the Cartesian path fails (no IK
#                                                      along the line from the
#                                                      stretched arm), PTP succeeds;
#   getting to target requires collision avoidance  -> a box stands in the way of
#                                                      both, RRTConnect goes around it.
# A Cartesian path to a joint goal moves the hand to the goal's hand pose (as MTC's
# CartesianPath does), so its final joint values may differ from the goal's.
# "PTP path" is taskc's Pilz-style ptp planner (a synchronized trapezoidal profile).
# Deviations: the demo sets panda_joint4 = 0 for the second
# state, above the Panda's joint limit (-0.0698); here it is that limit.
# Resolved interfaces: GEN FW (every initial state GEN, every fallback FW).
task: fallback strategies in MoveTo
robot: panda
start: ready
properties:
  group: panda_arm
planners:
  cartesian: {cartesian: {}}                # CartesianPath
  ptp: {ptp: {}}                            # PipelinePlanner("pilz_industrial_motion_planner", "PTP")
  rrtconnect: {ompl: RRTConnect}            # PipelinePlanner("ompl", "RRTConnect")
x-target: &target_state                     # "ready" with panda_joint1 = +tau/8
  joints:
    panda_joint1: 0.7853981633974483
    panda_joint2: -0.785
    panda_joint3: 0
    panda_joint4: -2.356
    panda_joint5: 0
    panda_joint6: 1.571
    panda_joint7: 0.785
stages:
  - alternatives: initial states
    stages:
      - fixed_state: close to target state in workspace
        state: {named: ready, joints: {panda_joint1: -0.7853981633974483}}
      - fixed_state: directly reachable without collision
        state: {named: ready, joints: {panda_joint1: 0.7853981633974483, panda_joint4: -0.0698}}
      - fixed_state: getting to target requires collision avoidance
        state: {named: ready, joints: {panda_joint1: -0.7853981633974483}}
        scene:
          objects:
            box:
              box: [0.2, 0.05, 0.64]
              pose: {frame: panda_link0, xyz: [0.3, 0, 0.32]}

  - fallbacks: move to other side
    stages:
      - move_to: Cartesian path
        planner: cartesian
        goal: *target_state
      - move_to: PTP path
        planner: ptp
        goal: *target_state
      - move_to: RRT path
        planner: rrtconnect
        goal: *target_state
