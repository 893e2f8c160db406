# expect: 12:25: stages[1].direction.joints: direction has zero length: every joint delta is 0
# joint deltas that are all zero
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - move_relative: turn
    planner: cartesian
    direction: {joints: {panda_joint1: 0.0, panda_joint2: 0}}
