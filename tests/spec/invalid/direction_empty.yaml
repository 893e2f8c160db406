# expect: 12:16: stages[1].direction: a direction needs 'linear', 'angular' or 'joints'
# a direction needs linear, angular or joints
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - move_relative: lift
    planner: cartesian
    direction: {frame: world}
