# expect: 10:5: stages[1]: fixed_state 'other' resolved generator: start interface (←) cannot connect to the end interface (→) of the previous stage 'start'; two generators in a row ('start', 'other') need a connect between them (in 't': GEN GEN CONN BW)
# expect: 13:5: stages[3]: move_to 'moved' resolved backward: end interface (←) does not match its container's (→); as the last stage of 't' it must write its end state (a generator or a forward propagator) (in 't': GEN GEN CONN BW)
# two generators in a row need a connect between them; a template's stages are checked too
task: t
robot: panda
planners:
  p: {joint_interpolation: {}}
stages:
  - current_state: start
  - fixed_state: other
  - connect: c
    planners: {panda_arm: p}
  - move_to: moved
    planner: p
    group: panda_arm
    goal: ready
