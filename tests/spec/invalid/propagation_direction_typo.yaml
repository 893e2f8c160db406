# expect: 13:16: stages[1].direction: expected 'forward' or 'backward', got 'fwd' (did you mean 'forward'?)
# direction of a propagator is forward or backward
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
    direction: fwd
