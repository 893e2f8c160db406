# expect: 10:8: start: expected a named state, a list of named states, or {named, joints, attached}, got 5
# start is a named state, a list of them, or joints
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
start: 5
