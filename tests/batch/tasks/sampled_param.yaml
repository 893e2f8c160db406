# A testbot task with parameters: the pillar's position and the goal state (fast to plan).
parameters:
  pillar_x: 0.15
  goal: side
task: sampled connect
robot: testbot
scene:
  objects:
    pillar: {box: [0.06, 0.06, 0.06], pose: {xyz: [$pillar_x, 0.15, 0.74]}}
start: home
planners:
  sampling: {ompl: RRTConnect}
stages:
  - current_state: current state
  - connect: go around
    planners: {arm: sampling}
  - fixed_state: goal
    state: $goal
