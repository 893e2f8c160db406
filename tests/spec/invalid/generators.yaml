# expect: 14:7: stages[1].stage: missing required key 'monitor'
# expect: 15:20: stages[1].stage.angle_delta: angle_delta must be non-zero
# expect: 22:28: stages[2].stage.sample[0].dimension: expected 'x', 'y', 'z', 'roll', 'pitch' or 'yaw', got 'rol' (did you mean 'roll'?)
# generator parameters
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - compute_ik: grasp
    stage:
      generate_grasp_pose: grasps
      angle_delta: 0
      object: bottle
  - compute_ik: random
    stage:
      generate_random_pose: samples
      monitor: start
      pose: {xyz: [0, 0, 0]}
      sample: [{dimension: rol, width: 0.1}]
