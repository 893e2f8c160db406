# expect: 12:11: stages[1].noop: expected a string, got 5
# expect: 13:11: stages[2].noop: must not be empty
# expect: 14:10: stages[3].noop: expected a string, got nothing (null)
# a stage's name is a non-empty string
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - noop: 5
  - noop: ''
  - noop:
