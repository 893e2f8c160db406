# A small plannable task using the stage types no other compile test builds.
task: small types
robot: panda
scene:
  objects:
    table: {box: [0.4, 0.5, 0.1], pose: {xyz: [0.5, -0.25, -0.05]}}
start: [ready, open]
properties: {group: panda_arm, eef: hand}
planners:
  sampling: {ompl: RRTConnect}
max_solutions: 1
seed: 3
stages:
  - current_state: start
  - fix_collision_objects: unstick
    max_penetration: 0.01
  - limit_solutions: best one
    max_solutions: 1
    stage:
      pass_through: re-cost
      cost: {constant: 1.5}
      stage:
        noop: nothing
  - connect: to the random pose
    planners: {panda_arm: sampling}
  - compute_ik: random IK
    stage:
      generate_random_pose: random poses
      monitor: start
      pose: {frame: world, xyz: [0.4, 0.1, 0.4], rpy: [3.1416, 0, 0]}
      max_solutions: 3
      sample:
        - {dimension: x, width: 0.05}
