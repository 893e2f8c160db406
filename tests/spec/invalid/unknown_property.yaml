# expect: 11:3: properties.gruop: unknown property 'gruop' (did you mean 'group'?)
# a misspelt inherited property
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
properties:
  gruop: panda_arm
