# expect: 15:5: stages[2]: pick 'Pick' needs 'eef': set it here or in 'properties:' of an enclosing container or the task
# expect: 20:7: stages[2].stage: simple_grasp 'Grasp' needs the gripper state 'grasp': set it on its pose generator 'grasp poses' or in 'properties:'
# the manipulation templates need an end effector, an object and the gripper states
task: t
robot: panda
scene:
  objects:
    object: {box: [0.1, 0.05, 0.03], pose: {xyz: [0.30702, 0, 0.285]}}
planners:
  sampling: {ompl: RRTConnect}
stages:
  - current_state: current
  - connect: c
    planners: {panda_arm: sampling}
  - pick: Pick
    object: object
    approach_motion: {direction: {frame: world, linear: [0, 0, -1]}}
    lift_motion: {direction: {frame: world, linear: [0, 0, 1]}}
    stage:
      simple_grasp: Grasp
      stage:
        generate_grasp_pose: grasp poses
        pregrasp: open
        monitor: current
