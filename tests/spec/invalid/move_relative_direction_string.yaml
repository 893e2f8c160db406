# expect: 12:16: stages[1].direction: the 'direction' of move_relative is the motion, e.g. {frame: world, linear: [0, 0, 1]}; to restrict propagation write 'propagate: forward'
# move_relative's direction is the motion, not the propagation
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - move_relative: lift
    planner: cartesian
    direction: forward
