# expect: 12:15: stages[1].planners: must not be empty (expected at least 1 entry)
# expect: 14:15: stages[2].planners: expected a mapping, got a list
# connect needs a planner per group
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - connect: c
    planners: {}
  - connect: d
    planners: [panda_arm]
