# expect: 14:5: stages[1].goal: duplicate key 'goal' (first defined at line 12)
# the same key twice in a stage
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - move_to: open hand
    planner: sampling
    goal: open
    group: hand
    goal: close
