# A testbot task with real scene edits: hold the box, carry it while the arm bends, set it free.
task: carry box
robot: testbot
scene:
  objects:
    box: {box: [0.04, 0.04, 0.04], pose: {xyz: [0.0, 0.0, 1.0]}}
    post: {cylinder: {radius: 0.02, height: 0.2}, pose: {xyz: [-0.4, -0.4, 0.1]}}
start: home
planners:
  interpolation: {joint_interpolation: {max_step: 0.1}}
stages:
  - current_state: current state
  - modify_scene: grasp box
    allow_collisions: {object: box, with: gripper}
    attach: {object: box, link: flange}
  - move_to: bend
    group: arm
    goal: bent
    planner: interpolation
  - modify_scene: release box
    detach: {object: box, link: flange}
    forbid_collisions: {object: box, with: gripper}
  - modify_scene: tidy up
    remove: post
  - move_to: turn
    group: arm
    goal: side
    planner: interpolation
