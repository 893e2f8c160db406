# A testbot task planned by a sampling planner around an obstacle: the seed decides the path.
task: sampled connect
robot: testbot
scene:
  objects:
    pillar: {box: [0.06, 0.06, 0.06], pose: {xyz: [0.15, 0.15, 0.74]}}
start: home
planners:
  sampling: {ompl: RRTConnect}
stages:
  - current_state: current state
  - connect: go around
    planners: {arm: sampling}
  - fixed_state: goal
    state: side
