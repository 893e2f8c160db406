# MTC's pickplace.py demo with the pick/place templates (reference/mtc.md §8.7).
task: pick with templates
robot: panda
scene:
  objects:
    object:
      box: [0.1, 0.05, 0.03]
      pose: {xyz: [0.30702, 0, 0.285]}
start: ready
properties:
  eef: hand
  object: object
planners:
  sampling: {ompl: RRTConnect}
stages:
  - current_state: current
  - connect: connect to pick
    planners: {panda_arm: sampling}
  - pick: Pick
    approach_motion: {direction: {frame: world, linear: [0, 0, -1]}, distance: [0.03, 0.1]}
    lift_motion: {direction: {frame: panda_hand, linear: [0, 0, -1]}, distance: [0.03, 0.1]}
    planner: {cartesian: {max_velocity_scaling_factor: 0.1}}
    stage:
      simple_grasp: Grasp
      ik_frame: {link: panda_hand, xyz: [0, 0, 0.1034], quat: [1, 0, 0, 0]}
      stage:
        generate_grasp_pose: grasp poses
        angle_delta: 1.5708
        pregrasp: open
        grasp: close
        monitor: current
  - connect: connect to place
    planners: {panda_arm: sampling}
  - place: Place
    eef_frame: panda_link8
    place_motion: {direction: {frame: panda_hand, linear: [0, 0, 1]}, distance: [0.03, 0.1]}
    retract_motion: {direction: {frame: world, linear: [0, 0, 1]}, distance: [0.03, 0.1]}
    stage:
      simple_ungrasp: UnGrasp
      stage:
        generate_place_pose: place poses
        pose: {xyz: [-0.2, -0.6, 0]}
        monitor: Pick
