# yaml-language-server: $schema=../schemas/task.schema.json
#
# MoveIt Task Constructor's pick-and-place demo (as tasks/pick_place.yaml) written with
# the `pick` and `place` templates (MTC's Pick / Place containers around SimpleGrasp /
# SimpleUnGrasp). Same scene, robot, planners and parameters; with the same seed an
# exhaustive search (--max-solutions 0) finds the same solutions (costs and trajectories)
# as tasks/pick_place.yaml:
# - IK and connect draw their random numbers from the seed and the planning problem
#   (IK target and seed state; start and goal states), not from the stage's name, so
#   "grasp/compute ik" solves as "grasp pose IK" does;
# - the task has the same name, so the other stages outside the templates (open hand,
#   move home) have the same paths and so the same random streams;
# - the hand motions use the sampling planner, as in the demo (a one-joint motion:
#   the same straight path whatever the random numbers);
# - the demo's allow/forbid collision (object,support) around the lift sit just after
#   the grasp (inside the pick) and just after the pick; the place pose generator
#   monitors that "forbid" stage, whose end scene is the demo's "pick object" end.
# With --max-solutions N the first N found can differ: the templates nest the stages one
# container deeper, which changes the order the scheduler visits states in.
# The template stages have MTC's template names ("approach object", "grasp/compute ik",
# "place object", "retract", ...), and SimpleUnGrasp detaches before it opens the hand.
# Resolved interfaces: GEN FW CONN [BW [[GEN FW FW FW] FW] FW] FW CONN [BW [GEN FW FW FW] FW] FW.
task: pick and place
robot: panda
scene:
  objects:
    table:                                  # top surface at z = 0
      box: [0.4, 0.5, 0.1]
      pose: {frame: world, xyz: [0.5, -0.25, -0.05]}
    object:                                 # standing on the table
      cylinder: {radius: 0.02, height: 0.25}
      pose: {frame: world, xyz: [0.5, -0.25, 0.125]}
start: ready
properties:                                 # t.setProperty(...) on the task
  group: panda_arm
  eef: hand
  ik_frame: panda_link8
  pregrasp: open                            # the hand state "ungrasp" opens to
planners:
  sampling:                                 # PipelinePlanner() with the default OMPL planner
    ompl: RRTConnect
    goal_joint_tolerance: 1.0e-5
  cartesian:
    cartesian:
      step_size: 0.01
      max_velocity_scaling_factor: 1.0
      max_acceleration_scaling_factor: 1.0
max_solutions: 10
stages:
  - predicate_filter: applicability test
    predicate: object_not_attached
    object: object
    stage:
      current_state: current state

  - move_to: open hand
    planner: sampling
    group: hand
    goal: open

  - connect: move to pick
    planners: {panda_arm: sampling, hand: sampling}
    timeout: 5.0

  - pick: pick object
    object: object
    planner: cartesian
    approach_motion:
      direction: {frame: panda_link8, linear: [0, 0, 1]}
      distance: [0.1, 0.15]
    lift_motion:
      direction: {frame: world, linear: [0, 0, 1]}
      distance: [0.01, 0.1]
    stage:
      serial: grasp and release support
      stages:
        - simple_grasp: grasp
          planner: sampling                 # close the hand as the demo does
          max_ik_solutions: 8
          ik_frame:                         # grasp_frame_transform at the hand frame
            link: panda_link8
            xyz: [0, 0, 0.1]
            quat: [0.6532276, -0.2708611, 0.6532276, 0.2705951]
          stage:
            generate_grasp_pose: generate grasp pose
            marker_ns: grasp_pose
            pregrasp: open
            grasp: close
            angle_delta: 0.2617993877991494 # pi / 12: 24 grasp candidates
            monitor: open hand
        - modify_scene: allow collision (object,support)
          allow_collisions: {object: object, with: table}

  - modify_scene: forbid collision (object,support)
    forbid_collisions: {object: object, with: table}

  - connect: move to place
    planners: {panda_arm: sampling}
    timeout: 5.0

  - place: place object
    object: object
    planner: cartesian
    place_motion:
      direction: {frame: world, linear: [0, 0, -1]}
      distance: [0.03, 0.13]
    retract_motion:
      direction: {frame: panda_link8, linear: [0, 0, -1]}
      distance: [0.12, 0.25]
    stage:
      simple_ungrasp: ungrasp
      planner: sampling                     # open the hand as the demo does
      max_ik_solutions: 2
      ik_frame:
        link: panda_link8
        xyz: [0, 0, 0.1]
        quat: [0.6532276, -0.2708611, 0.6532276, 0.2705951]
      stage:
        generate_place_pose: generate place pose
        marker_ns: place_pose
        pose:                               # place_pose + half the height + place_surface_offset
          frame: world
          xyz: [0.6, -0.15, 0.1251]
        monitor: forbid collision (object,support)

  - move_to: move home
    planner: sampling
    goal: ready
    direction: forward
