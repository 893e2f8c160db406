# yaml-language-server: $schema=../schemas/task.schema.json
#
# tasks/pick_place.yaml with the object's position on the table as parameters:
# `taskc plan tasks/pick_place_param.yaml --param object_x=0.45` plans one
# position, `taskc batch tasks/sweeps/pick_place_grid.yaml --out DIR` a grid of
# them. The table is longer than the demo's (x from 0.3 m to 1.3 m), so the far
# end is out of the Panda's reach. The object is placed where the demo places it.
parameters:
  object_x: 0.5                             # m, the object's centre on the table
  object_y: -0.25
task: pick and place
robot: panda
scene:
  objects:
    table:                                  # top surface at z = 0
      box: [1.0, 0.6, 0.1]
      pose: {frame: world, xyz: [0.8, -0.2, -0.05]}
    object:                                 # standing on the table
      cylinder: {radius: 0.02, height: 0.25}
      pose: {frame: world, xyz: [$object_x, $object_y, 0.125]}
start: ready
properties:                                 # t.setProperty(...) on the task
  group: panda_arm
  eef: hand
  ik_frame: panda_link8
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
    predicate: object_not_attached          # "object with id 'object' is already attached ..."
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

  - serial: pick object
    stages:
      - move_relative: approach object
        planner: cartesian
        marker_ns: approach_object
        direction: {frame: panda_link8, linear: [0, 0, 1]}
        distance: [0.1, 0.15]

      - compute_ik: grasp pose IK
        max_ik_solutions: 8
        min_solution_distance: 1.0
        ik_frame:                           # grasp_frame_transform at the hand frame:
          link: panda_link8                 # xyz [0, 0, 0.1], rotation Rx(1.571)·Ry(0.785)·Rz(1.571)
          xyz: [0, 0, 0.1]                  # as the demo builds it (not URDF rpy order)
          quat: [0.6532276, -0.2708611, 0.6532276, 0.2705951]
        stage:
          generate_grasp_pose: generate grasp pose
          marker_ns: grasp_pose
          pregrasp: open
          object: object
          angle_delta: 0.2617993877991494   # pi / 12: 24 grasp candidates
          monitor: open hand

      - modify_scene: allow collision (hand,object)
        allow_collisions: {object: object, with: hand}

      - move_to: close hand
        planner: sampling
        group: hand
        goal: close

      - modify_scene: attach object
        attach: {object: object, link: panda_link8}

      - modify_scene: allow collision (object,support)
        allow_collisions: {object: object, with: table}

      - move_relative: lift object
        planner: cartesian
        ik_frame: panda_link8
        marker_ns: lift_object
        direction: {frame: world, linear: [0, 0, 1]}
        distance: [0.01, 0.1]

      - modify_scene: forbid collision (object,support)
        forbid_collisions: {object: object, with: table}

  - connect: move to place
    planners: {panda_arm: sampling}
    timeout: 5.0

  - serial: place object
    stages:
      - move_relative: lower object
        planner: cartesian
        marker_ns: lower_object
        direction: {frame: world, linear: [0, 0, -1]}
        distance: [0.03, 0.13]

      - compute_ik: place pose IK
        max_ik_solutions: 2
        ik_frame:                           # grasp_frame_transform, as above
          link: panda_link8
          xyz: [0, 0, 0.1]
          quat: [0.6532276, -0.2708611, 0.6532276, 0.2705951]
        stage:
          generate_place_pose: generate place pose
          marker_ns: place_pose
          object: object
          pose:                             # place_pose + half the height + place_surface_offset
            frame: world
            xyz: [0.6, -0.15, 0.1251]
          monitor: pick object

      - move_to: open hand
        planner: sampling
        group: hand
        goal: open

      - modify_scene: forbid collision (hand,object)
        forbid_collisions: {object: object, with: hand}

      - modify_scene: detach object
        detach: {object: object, link: panda_link8}

      - move_relative: retreat after place
        planner: cartesian
        ik_frame: panda_link8
        marker_ns: retreat
        direction: {frame: panda_link8, linear: [0, 0, -1]}
        distance: [0.12, 0.25]

  - move_to: move home
    planner: sampling
    goal: ready
    direction: forward                      # restrictDirection(FORWARD)
