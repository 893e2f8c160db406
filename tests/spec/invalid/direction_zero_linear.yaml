# expect: 12:39: stages[1].direction.linear: direction has zero length: give a non-zero linear or angular part
# a direction of zero length
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - move_relative: lift
    planner: cartesian
    direction: {frame: world, linear: [0, 0, 0]}
    distance: [0.01, 0.1]
