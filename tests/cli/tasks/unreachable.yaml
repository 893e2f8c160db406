# A testbot task whose goal is 3 m away: the arm cannot reach it, planning finds no solution.
task: out of reach
robot: testbot
start: home
planners:
  interpolation: {joint_interpolation: {max_step: 0.1}}
stages:
  - current_state: current state
  - move_to: reach far goal
    group: arm
    goal: {frame: world, xyz: [3.0, 0.0, 0.5]}
    planner: interpolation
