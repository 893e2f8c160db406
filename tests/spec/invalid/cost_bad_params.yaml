# expect: 14:59: stages[1].cost.path_length.weights: give joints or weights, not both
# expect: 17:24: stages[2].cost.clearance.with_wrld: unknown key 'with_wrld' (did you mean 'with_world'?)
# expect: 20:60: stages[3].cost.distance_to_reference.mode: expected 'auto', 'start_interface', 'end_interface' or 'trajectory', got 'average'
# cost term parameter keys
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - connect: c
    planners: {panda_arm: sampling}
    cost: {path_length: {joints: [panda_joint1], weights: {panda_joint1: 2}}}
  - connect: d
    planners: {panda_arm: sampling}
    cost: {clearance: {with_wrld: false}}
  - connect: e
    planners: {panda_arm: sampling}
    cost: {distance_to_reference: {reference: ready, mode: average}}
