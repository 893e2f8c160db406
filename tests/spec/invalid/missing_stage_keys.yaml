# expect: 11:5: stages[1]: missing required key 'goal'
# expect: 11:5: stages[1]: missing required key 'planner'
# move_to needs a planner and a goal
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - move_to: open hand
    group: hand
