# expect: 10:28: planners.both.multi[1]: unknown planner 'cartesion'; valid: both, sampling
# expect: 14:14: stages[1].planner: unknown planner 'samplng' (did you mean 'sampling'?)
# expect: 16:5: stages[2]: connect 'c' resolved connect: end interface (←) does not match its container's (→); as the last stage of 't' it must write its end state (a generator or a forward propagator) (in 't': GEN FW CONN)
# expect: 17:43: stages[2].planners.hand: unknown planner 'interpolation'; valid: both, sampling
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
