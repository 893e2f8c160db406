# Invalid on purpose: an unknown group and an unknown named state.
task: broken
robot: testbot
start: home
planners:
  interpolation: {joint_interpolation: {max_step: 0.1}}
stages:
  - current_state: current state
  - move_to: bend
    group: armm
    goal: bentt
    planner: interpolation
