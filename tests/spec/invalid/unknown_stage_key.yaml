# expect: 11:5: stages[1]: missing required key 'planner'
# expect: 12:5: stages[1].plannr: unknown key 'plannr' (did you mean 'planner'?)
# a misspelt key in a stage
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - move_to: open hand
    plannr: sampling
    goal: open
