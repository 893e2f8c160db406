# Pick and place with a robot given only by its MoveIt config package (test data in
# tests/data/moveit): groups, end effector, states and limits come from its SRDF and
# joint_limits.yaml, the URDF from its .urdf.xacro.
task: mini pick and place
robot:
  moveit_config: ../../data/moveit/mini_moveit_config
  package_dirs: [../../data/moveit]
scene:
  objects:
    table:
      box: [0.3, 0.5, 0.04]
      pose: {frame: world, xyz: [0.35, 0.0, -0.02]}
    object:
      cylinder: {radius: 0.015, height: 0.06}
      pose: {frame: world, xyz: [0.3, -0.1, 0.03]}
start: ready
properties:
  group: arm
  eef: hand
  ik_frame: {link: flange, xyz: [0, 0, 0.075], rpy: [3.141592653589793, 0, 0]}
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {step_size: 0.01}}
stages:
  - current_state: current state
  - move_to: open hand
    planner: sampling
    group: gripper
    goal: open
  - connect: move to pick
    planners: {arm: sampling}
    timeout: 5.0
  - serial: pick object
    stages:
      - move_relative: approach object
        planner: cartesian
        direction: {frame: flange, linear: [0, 0, 1]}
        distance: [0.03, 0.08]
      - compute_ik: grasp pose IK
        max_ik_solutions: 4
        stage:
          generate_grasp_pose: generate grasp pose
          pregrasp: open
          object: object
          angle_delta: 0.5235987755982988
          monitor: open hand
      - modify_scene: allow collision (hand,object)
        allow_collisions: {object: object, with: hand}
      - move_to: close hand
        planner: sampling
        group: gripper
        goal: close
      - modify_scene: attach object
        attach: {object: object, link: flange}
      - modify_scene: allow collision (object,support)
        allow_collisions: {object: object, with: table}
      - move_relative: lift object
        planner: cartesian
        direction: {frame: world, linear: [0, 0, 1]}
        distance: [0.02, 0.06]
      - modify_scene: forbid collision (object,support)
        forbid_collisions: {object: object, with: table}
  - connect: move to place
    planners: {arm: sampling}
    timeout: 5.0
  - serial: place object
    stages:
      - move_relative: lower object
        planner: cartesian
        direction: {frame: world, linear: [0, 0, -1]}
        distance: [0.02, 0.06]
      - compute_ik: place pose IK
        max_ik_solutions: 2
        stage:
          generate_place_pose: generate place pose
          object: object
          pose: {frame: world, xyz: [0.3, 0.1, 0.0301]}
          monitor: pick object
      - move_to: open hand
        planner: sampling
        group: gripper
        goal: open
      - modify_scene: forbid collision (hand,object)
        forbid_collisions: {object: object, with: hand}
      - modify_scene: detach object
        detach: {object: object, link: flange}
      - move_relative: retreat after place
        planner: cartesian
        direction: {frame: flange, linear: [0, 0, -1]}
        distance: [0.03, 0.08]
  - move_to: move home
    planner: sampling
    goal: ready
