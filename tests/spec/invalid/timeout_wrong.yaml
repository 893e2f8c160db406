# expect: 14:14: stages[1].timeout: expected a number, got '1s'
# expect: 17:14: stages[2].timeout: must be greater than 0, got 0
# timeouts are positive numbers of seconds
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - move_to: home
    planner: sampling
    goal: ready
    timeout: 1s
  - connect: c
    planners: {panda_arm: sampling}
    timeout: 0
