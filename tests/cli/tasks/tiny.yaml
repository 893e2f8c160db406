# A tiny testbot task for the `taskc plan` tests: bend the arm, then let the gripper touch the box.
task: tiny move
robot: testbot
scene:
  objects:
    box: {box: [0.05, 0.05, 0.05], pose: {xyz: [0.3, 0.3, 0.1]}}
start: home
planners:
  interpolation: {joint_interpolation: {max_step: 0.1}}
stages:
  - current_state: current state
  - move_to: bend
    group: arm
    goal: bent
    planner: interpolation
  - modify_scene: allow box
    allow_collisions: {object: box, with: gripper}
  - move_to: turn
    group: arm
    goal: side
    planner: interpolation
