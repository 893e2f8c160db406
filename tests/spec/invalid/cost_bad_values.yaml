# expect: 14:25: stages[1].cost.link_motion: expected a string, got 5
# expect: 17:22: stages[2].cost.constant: expected a number, got 'abc'
# expect: 20:11: stages[3].cost: cost term 'constant' needs a value, e.g. {constant: ...}
# cost term parameters of the wrong type
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - connect: c
    planners: {panda_arm: sampling}
    cost: {link_motion: 5}
  - connect: d
    planners: {panda_arm: sampling}
    cost: {constant: abc}
  - connect: e
    planners: {panda_arm: sampling}
    cost: constant
