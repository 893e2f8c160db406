# expect: 9:30: planners.a.cartesian.step_size: must be greater than 0, got -0.01
# expect: 10:13: planners.b.ompl: 'RRT-Connect' is not an OMPL planner name (e.g. RRTConnect)
# expect: 11:29: planners.c.joint_interpolation.max_stepp: unknown key 'max_stepp' (did you mean 'max_step'?)
# expect: 12:54: planners.d.max_velocity_scaling_factor: must be at most 1, got 1.5
# planner parameters
task: t
robot: panda
planners:
  a: {cartesian: {step_size: -0.01}}
  b: {ompl: RRT-Connect}
  c: {joint_interpolation: {max_stepp: 0.1}}
  d: {ompl: RRTConnect, max_velocity_scaling_factor: 1.5}
stages:
  - current_state: start
