# expect: 12:5: stages[1]: modify_scene needs at least one edit: add, remove, move, attach, detach, allow_collisions, forbid_collisions
# expect: 14:13: stages[2].attach: missing required key 'link'
# expect: 16:53: stages[3].allow_collisions.with[1]: expected a string, got 5
# modify_scene needs edits, and complete ones
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - modify_scene: nothing
  - modify_scene: attach
    attach: {object: bottle}
  - modify_scene: allow
    allow_collisions: {object: bottle, with: [hand, 5]}
