# yaml-language-server: $schema=../schemas/task.schema.json
#
# The MTC paper's pouring task (Fig. 5) on the UR5: pick the bottle from the table,
# carry it upright (a path constraint) to above the glass, pour (the `move_along`
# stage tilts the bottle's tip over the glass and back, along waypoints given
# relative to the glass), carry it upright to its place location, set it down,
# release it and retreat. Both "bottle above glass" and "bottle place location"
# monitor the grasp, so the bottle is poured and set down with the grasp it was
# picked with. Stage names follow Fig. 5.
# Resolved interfaces: GEN FW CONN [BW [GEN FW FW FW] FW] CONN GEN FW CONN [BW [GEN FW FW FW] FW].
task: pouring task
robot: ur5
scene:
  objects:
    table:                                  # top surface at z = 0
      box: [0.6, 0.8, 0.04]
      pose: {frame: world, xyz: [0.45, 0.0, -0.02]}
    glass:
      cylinder: {radius: 0.04, height: 0.1}
      pose: {frame: world, xyz: [0.45, 0.15, 0.05]}
    bottle:                                 # standing on the table, 0.5 mm above it
      cylinder: {radius: 0.03, height: 0.2}
      pose: {frame: world, xyz: [0.45, -0.15, 0.1005]}
      subframes:
        tip: {xyz: [0, 0, 0.1]}             # the bottle's opening
start: [up, close]
properties:
  group: manipulator
  eef: gripper
  object: bottle
x-upright: &upright                         # keep the bottle upright: any rotation about z
  orientation:
    link: bottle
    rpy: [0, 0, 0]
    tolerance: [0.2, 0.2, 3.1416]
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {step_size: 0.005}}
  interpolation: {joint_interpolation: {}}
  transit: {multi: [interpolation, sampling]}   # a straight joint path if it stays upright
max_solutions: 1
stages:
  - current_state: current state

  - move_to: open gripper
    planner: interpolation
    group: gripper
    goal: open

  - connect: move to pick
    planners: {manipulator: sampling}

  - pick: pick bottle
    planner: cartesian
    approach_motion:
      direction: {frame: tool0, linear: [0, 0, 1]}
      distance: [0.05, 0.12]
    lift_motion:
      direction: {frame: world, linear: [0, 0, 1]}
      distance: [0.05, 0.1]
    stage:
      simple_grasp: grasp
      max_ik_solutions: 2
      ik_frame:                             # the tcp; x of the grasp frame = the approach
        link: tool0                         # (tool0 z), z of the grasp frame (the bottle's
        xyz: [0, 0, 0.1]                    # axis) = tool0 x: the fingers close horizontally
        quat: [0.7071068, 0, 0.7071068, 0]
      stage:
        generate_grasp_pose: grasp pose
        angle_delta: 0.5236                 # pi / 6: 12 grasp frames about the bottle's axis
        pregrasp: open
        grasp: close
        monitor: open gripper

  - connect: move to pouring start
    planners: {manipulator: transit}
    timeout: 0.5                            # per pair; most are solved by the straight line
    path_constraints: *upright

  - compute_ik: pouring start IK
    ik_frame: bottle/tip
    max_ik_solutions: 2
    stage:
      generate_pose: bottle above glass
      pose: {frame: glass, xyz: [0, -0.10, 0.20]}
      monitor: pick bottle/grasp

  - move_along: pouring
    planner: cartesian
    ik_frame: bottle/tip
    frame: glass
    timeout: 5.0
    waypoints:                              # the tip over the glass: tilt, hold, tilt back
      - {xyz: [0, -0.06, 0.17], rpy: [-0.7, 0, 0]}
      - {xyz: [0, -0.045, 0.15], rpy: [-1.4, 0, 0]}
      - {xyz: [0, -0.045, 0.15], rpy: [-2.0, 0, 0]}
      - {xyz: [0, -0.06, 0.17], rpy: [-0.7, 0, 0]}
      - {xyz: [0, -0.10, 0.20]}

  - connect: move to place
    planners: {manipulator: transit}
    timeout: 0.5                            # per pair; most are solved by the straight line
    path_constraints: *upright

  - place: place bottle
    planner: cartesian
    place_motion:                           # "set down bottle", planned backward
      direction: {frame: world, linear: [0, 0, -1]}
      distance: [0.03, 0.1]
    retract_motion:                         # "retreat gripper"
      direction: {frame: tool0, linear: [0, 0, -1]}
      distance: [0.05, 0.1]
    stage:
      simple_ungrasp: release bottle
      stage:
        generate_place_pose: bottle place location
        pose: {frame: world, xyz: [0.4, -0.25, 0.1005]}
        monitor: pick bottle/grasp
