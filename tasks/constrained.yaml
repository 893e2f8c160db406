# yaml-language-server: $schema=../schemas/task.schema.json
#
# MoveIt Task Constructor's Python demo "constrained.py" (demo/scripts) on the Panda:
# add a spherical obstacle and a small box held in the hand, then move the hand
# 0.4 m along world y with the sampling planner while the box stays level: its
# orientation may deviate by at most 0.1 rad about x and y (any rotation about z).
# Deviations: the current state is "ready" with the hand "open" around the box (the
# demo's robot starts in "ready"; closed fingers would be inside the box, and the scene
# edit fails in collision). The constraint is the demo's, with MoveIt's semantics: the
# rotation from the box's orientation at the start of the motion to its current one, as
# a rotation vector, at most 0.1 rad about the box's x and y axes, z free (3.14).
# Resolved interfaces: GEN FW FW.
task: constrained
robot: panda
start: [ready, open]
planners:
  sampling: {ompl: RRTConnect}              # PipelinePlanner() with the default OMPL planner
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

  - move_relative: y +0.4
    planner: sampling
    group: panda_arm
    timeout: 5.0
    direction: {frame: world, linear: [0, 0.4, 0]}
    path_constraints:
      orientation:
        link: object
        tolerance: [0.1, 0.1, 3.14]
        parameterization: rotation_vector
