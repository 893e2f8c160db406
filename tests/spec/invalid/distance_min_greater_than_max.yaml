# expect: 13:15: stages[1].distance: min distance 0.2 is greater than max distance 0.1
# distance [min, max] with min > max
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - move_relative: lift
    planner: cartesian
    direction: {frame: world, linear: [0, 0, 1]}
    distance: [0.2, 0.1]
