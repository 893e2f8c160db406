# expect: 11:5: stages[1]: missing required key 'stages'
# expect: 13:13: stages[2].stages: expected a list, got a mapping
# containers need stages
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - serial: pick
  - alternatives: either
    stages: {a: 1}
