# expect: 10:5: stages[1]: the stage type must be the first key: put 'move_to' before 'group'
# the stage type must be the first key
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - group: hand
    move_to: open hand
    planner: sampling
    goal: open
