# expect: 16:50: stages[1].stages[0].stage.pose.xyz[2]: expected a number, got 'zero'
# errors deep in the tree keep their full path
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - serial: pick object
    stages:
      - compute_ik: grasp pose IK
        stage:
          generate_pose: target
          monitor: start
          pose: {frame: panda_link8, xyz: [0, 0, zero]}
