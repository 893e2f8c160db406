# expect: 10:1: max_solution: unknown key 'max_solution' (did you mean 'max_solutions'?)
# a misspelt top-level key
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
max_solution: 10
