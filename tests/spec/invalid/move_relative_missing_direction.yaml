# expect: 10:5: stages[1]: missing required key 'direction'
# move_relative needs a direction
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - move_relative: lift
    planner: cartesian
    distance: [0.01, 0.1]
