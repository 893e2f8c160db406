# expect: 12:14: stages[1].planner: expected a planner name (from 'planners:') or a planner definition, got 5
# expect: 15:38: stages[2].planner.cartesian.step_size: expected a number, got 'fine'
# a stage's planner is a name or a definition
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - move_to: a
    planner: 5
    goal: ready
  - move_to: b
    planner: {cartesian: {step_size: fine}}
    goal: ready
