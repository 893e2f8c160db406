# expect: 11:5: stages[1]: missing required key 'max_penetration'
# expect: 12:16: stages[1].direction: direction has zero length
# fix_collision_objects needs max_penetration; its direction is a vector
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - fix_collision_objects: fix
    direction: [0, 0, 0]
