# expect: 9:28: planners.both.multi[1]: unknown planner 'cartesion'; valid: both, sampling
# expect: 13:14: stages[1].planner: unknown planner 'samplng' (did you mean 'sampling'?)
# expect: 16:43: stages[2].planners.hand: unknown planner 'interpolation'; valid: both, sampling
# stages name planners defined under planners:
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  both: {multi: [sampling, cartesion]}
stages:
  - current_state: start
  - move_to: home
    planner: samplng
    goal: ready
  - connect: c
    planners: {panda_arm: sampling, hand: interpolation}
