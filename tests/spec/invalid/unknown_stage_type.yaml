# expect: 10:5: stages[1]: unknown stage type 'movto' (did you mean 'move_to'?)
# a misspelt stage type
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - movto: open hand
    planner: sampling
    goal: open
