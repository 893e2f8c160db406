# expect: 7:10: planners.cart: unknown planner kind 'cartesan' (did you mean 'cartesian'?)
# expect: 8:9: planners.none: expected a planner definition, e.g. {ompl: RRTConnect}, got an empty mapping
# a misspelt planner kind
task: t
robot: panda
planners:
  cart: {cartesan: {step_size: 0.01}}
  none: {}
stages:
  - current_state: start
