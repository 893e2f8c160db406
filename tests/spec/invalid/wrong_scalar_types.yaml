# expect: 12:16: max_solutions: expected an integer, got 'ten'
# expect: 13:10: timeout: must be greater than 0, got -5
# expect: 14:7: seed: expected an integer, got true
# numbers and integers of the wrong kind
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
max_solutions: ten
timeout: -5
seed: true
