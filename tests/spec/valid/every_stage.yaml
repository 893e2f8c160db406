# Every stage type and most keys, in one schema-valid task (not a plannable one).
task: every stage
robot: panda
scene: scenes/bottle.yaml
start: [ready, open]
properties:
  group: panda_arm
  eef: hand
  ik_frame: {link: panda_link8, xyz: [0, 0, 0.1], rpy: [1.571, 0.785, 1.571]}
  object: bottle
  pregrasp: open
  grasp: {joints: {panda_finger_joint1: 0.01}}
  max_ik_solutions: 4
planners:
  sampling: {ompl: RRTConnect, timeout: 5, num_planning_attempts: 2, params: {range: 0.2}}
  star: {ompl: RRTstar, simplify: false, max_velocity_scaling_factor: 0.5}
  cartesian: {cartesian: {step_size: 0.005, min_fraction: 0.9, precision: {translational: 0.002}}}
  interpolation: {joint_interpolation: {max_step: 0.05}}
  defaults: {joint_interpolation: }
  either: {multi: [star, sampling]}
templates:
  cartesian module: {include: templates/cartesian_module.yaml}
x-hand: &hand {group: hand, planner: interpolation}
max_solutions: 5
timeout: 30
seed: 7
pruning: true
stages:
  - predicate_filter: applicability test
    predicate: object_not_attached
    stage:
      current_state: current state
  - use: cartesian module
  - use: cartesian module
    name: again
    properties: {group: panda_arm}
  - move_to: open hand
    <<: *hand
    goal: open
    cost: trajectory_duration
  - move_to: joint goal
    planner: sampling
    goal: {joints: {panda_joint1: 0.5}, named: ready}
    direction: forward
    path_constraints:
      orientation: {link: panda_hand, tolerance: [0.1, 0.1, 3.1416]}
  - move_to: pose goal
    planner: {cartesian: {}}
    goal: {frame: bottle, xyz: [0, 0, 0.2], rpy: [3.1416, 0, 0]}
    ik_frame: panda_hand
    timeout: 2
  - move_relative: joint offset
    planner: interpolation
    direction: {joints: {panda_joint1: 0.5236, panda_joint3: -0.5236}}
    propagate: forward
  - move_relative: twist
    planner: cartesian
    direction: {frame: panda_hand, linear: [0, 0, 1], angular: [0, 0, 0.5]}
    distance: 0.1
    cost: {link_motion: panda_hand}
  - connect: transit
    planners: {panda_arm: either, hand: {joint_interpolation: {max_step: 0.2}}}
    merge_mode: sequential
    max_distance: 0.02
    cost: {distance_to_reference: {reference: ready, mode: trajectory, weights: {panda_joint1: 2}}}
    path_constraints:
      orientation:
        - {link: bottle, tolerance: [0.1, 0.1, 3.1416], rpy: [0, 0, 0], weight: 0.5}
      position:
        - {link: panda_hand, box: [1.0, 1.0, 0.6], xyz: [0.4, 0, 0.5], rpy: [0, 0, 0.2]}
        - {link: panda_hand, target_point_offset: [0, 0, 0.1], sphere: 0.9, xyz: [0, 0, 0.4]}
      joint:
        - {joint: panda_joint1, position: 0, tolerance_above: 2.8, tolerance_below: 2.8}
  - alternatives: grasps
    stages:
      - compute_ik: grasp pose IK
        max_ik_solutions: 8
        min_solution_distance: 1.0
        ignore_collisions: false
        default_pose: ready
        cost: {clearance: {cumulative: true, mode: start_interface}}
        stage:
          generate_grasp_pose: generate grasp pose
          angle_delta: 0.2618
          rotation_axis: [0, 0, 1]
          monitor: open hand
      - compute_ik: random IK
        stage:
          generate_random_pose: random poses
          monitor: current state
          pose: {frame: bottle}
          max_solutions: 10
          sample:
            - {dimension: x, width: 0.05}
            - {dimension: yaw, width: 0.3, distribution: normal}
      - compute_ik: fixed IK
        target_pose: {frame: world, xyz: [0.3, 0, 0.35], rpy: [0, 3.1416, 0]}
        stage:
          fixed_state: fixed
          state: {joints: {panda_joint1: 0.1}}
          ignore_collisions: true
  - fallbacks: move or not
    stages:
      - limit_solutions: best two
        max_solutions: 2
        stage:
          pass_through: re-cost
          cost: {constant: 2.5}
          stage:
            noop: nothing
      - noop: always
        forward_properties: [object, eef]
        marker_ns: noop
  - merger: hand and arm
    stages:
      - move_to: close
        planner: interpolation
        group: hand
        goal: close
      - move_to: extend
        planner: interpolation
        goal: extended
        cost: {path_length: {weights: {panda_joint1: 2.0}}}
  - modify_scene: edit
    add:
      box: {box: [0.1, 0.1, 0.1], pose: {frame: panda_link0, xyz: [0.3, 0, 0.32]}}
    remove: ball
    move: {glass: {xyz: [0.5, -0.3, 0.05]}}
    attach: [{object: bottle, link: panda_hand}]
    detach: {object: [box]}
    allow_collisions: {object: bottle, with: [hand, table]}
    forbid_collisions: [{object: bottle}]
  - fix_collision_objects: unstick
    max_penetration: 0.01
    direction: [0, 0, 1]
    propagate: backward
  - move_along: pour
    planner: cartesian
    ik_frame: {link: bottle, xyz: [0, 0, 0.1]}
    frame: glass
    waypoints:
      - {xyz: [0, 0.05, 0.2]}
      - {xyz: [0, 0.02, 0.15], rpy: [1.2, 0, 0]}
  - pick: pick
    object: bottle
    eef_frame: panda_hand
    planner: {cartesian: {max_velocity_scaling_factor: 0.1}}
    approach_motion: {direction: {frame: world, linear: [0, 0, -1]}, distance: [0.03, 0.1]}
    lift_motion: {direction: {frame: panda_hand, linear: [0, 0, -1]}, distance: [0.03, 0.1]}
    stage:
      simple_grasp: grasp
      ik_frame: {link: panda_hand, xyz: [0, 0, 0.1034], quat: [1, 0, 0, 0]}
      stage:
        generate_grasp_pose: grasp poses
        angle_delta: 1.5708
        pregrasp: open
        grasp: close
        monitor: current state
  - place: place
    place_motion: {direction: {frame: panda_hand, linear: [0, 0, 1]}, distance: [0.03, 0.1]}
    retract_motion: {direction: {frame: world, linear: [0, 0, 1]}}
    stage:
      simple_ungrasp: ungrasp
      planner: interpolation
      stage:
        generate_place_pose: place poses
        pose: {xyz: [-0.2, -0.6, 0]}
        allow_z_flip: true
        monitor: pick
  - generate_pose: lone pose
    monitor: current state
    pose: {frame: panda_link8, xyz: [0, 0, 0.2]}
