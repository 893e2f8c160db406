# expect: 4:8: robot: unknown robot 'pand' (did you mean 'panda'?); give a bundled robot or a path to a config
# an unknown robot is reported at robot:, with the closest bundled robot
task: t
robot: pand
stages:
  - current_state: start
