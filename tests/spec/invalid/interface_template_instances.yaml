# expect: 12:9: templates.module.stages[0]: fixed_state 'inner' resolved generator: start interface (←) does not match its container's (→); as the first stage of 'module' it must read its start state (a connect or a forward propagator) (in 'module': GEN FW) (template instance at line 19)
# expect: 19:5: stages[1]: serial 'module' resolved generator: start interface (←) cannot connect to the end interface (→) of the previous stage 'start'; two generators in a row ('start', 'module') need a connect between them (in 't': GEN [GEN FW] CONN [GEN FW])
# interface errors in template instances: the instance at its use: line, its stages in the template
task: t
robot: panda
planners:
  p: {joint_interpolation: {}}
templates:
  module:
    serial: module
    stages:
      - fixed_state: inner
      - move_to: m
        planner: p
        group: panda_arm
        goal: ready
stages:
  - current_state: start
  - use: module
  - connect: c
    planners: {panda_arm: p}
  - use: module
    name: again
