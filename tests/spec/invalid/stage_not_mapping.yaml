# expect: 10:5: stages[1]: expected a stage: a mapping whose first key is its type, e.g. '- move_to: NAME', got 'noop'
# a stage is a mapping, not a bare string
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - noop
