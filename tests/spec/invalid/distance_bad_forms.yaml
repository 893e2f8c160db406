# expect: 16:15: stages[1].distance: expected 2 numbers [min, max], got 1
# expect: 20:16: stages[2].distance[0]: must be at least 0, got -0.1
# expect: 24:15: stages[3].distance: must be greater than 0, got 0
# expect: 28:15: stages[4].distance: expected a number, got 'far'
# distance is d > 0 or [min, max] with min, max >= 0
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - move_relative: a
    planner: cartesian
    direction: {linear: [0, 0, 1]}
    distance: [0.1]
  - move_relative: b
    planner: cartesian
    direction: {linear: [0, 0, 1]}
    distance: [-0.1, 0.2]
  - move_relative: c
    planner: cartesian
    direction: {linear: [0, 0, 1]}
    distance: 0
  - move_relative: d
    planner: cartesian
    direction: {linear: [0, 0, 1]}
    distance: far
