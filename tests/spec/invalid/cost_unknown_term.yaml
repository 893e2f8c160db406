# expect: 13:12: stages[1].cost: unknown cost term 'path_lenght' (did you mean 'path_length'?)
# expect: 16:11: stages[2].cost: unknown cost term 'trajectory_duraton' (did you mean 'trajectory_duration'?)
# a misspelt cost term
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - connect: c
    planners: {panda_arm: sampling}
    cost: {path_lenght: {}}
  - connect: d
    planners: {panda_arm: sampling}
    cost: trajectory_duraton
