# yaml-language-server: $schema=../schemas/task.schema.json
#
# The scene edit of MoveIt Task Constructor's Python demo "constrained.py" (demo/scripts)
# on the Panda, as one modify_scene with several changes: add a spherical obstacle, add a
# small box in the closed hand, attach it to panda_hand and let the hand touch it; then
# move the hand. One stage's changes are one edit, as a planning-scene diff is in MoveIt:
# the fingers are inside the box only until the same stage allows it.
# Deviations: the motion is a Cartesian move 0.2 m along world -y without the demo's
# orientation constraint (tasks/constrained.yaml ports the whole demo), and the edit
# also allows hand-box contact, which closed fingers need.
# Resolved interfaces: GEN FW FW.
task: constrained scene edit
robot: panda
start: ready
planners:
  cartesian: {cartesian: {}}
stages:
  - current_state: current state

  - modify_scene: modify planning scene
    add:
      obstacle:
        sphere: {radius: 0.1}
        pose: {frame: world, xyz: [0.3, 0.2, 0.5]}
      object:
        box: [0.1, 0.05, 0.03]
        pose: {frame: world, xyz: [0.30702, 0, 0.485], quat: [0.7071068, 0, 0, 0.7071068]}
    attach: {object: object, link: panda_hand}
    allow_collisions: {object: object, with: hand}

  - move_relative: y -0.2
    planner: cartesian
    group: panda_arm
    direction: {frame: world, linear: [0, -0.2, 0]}
