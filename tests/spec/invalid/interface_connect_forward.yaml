# expect: 11:5: stages[2]: move_to 'home' resolved forward: configured forward interface (→ →) does not match the expected one (← ?); start interface (→) cannot connect to the end interface (←) of the previous stage 'c'; after a connect 'c' must come a backward propagator or a generator (in 't': GEN CONN FW)
# MTC troubleshooting: current_state -> connect -> move_to restricted forward fails at move_to
task: t
robot: panda
planners:
  p: {ompl: RRTConnect}
stages:
  - current_state: start
  - connect: c
    planners: {panda_arm: p}
  - move_to: home
    planner: p
    group: panda_arm
    goal: ready
    direction: forward
