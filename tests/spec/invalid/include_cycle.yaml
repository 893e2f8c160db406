# expect: includes/cycle_b.yaml:1:10: templates.a.stages[0]: include cycle: 'cycle_a.yaml' is already being included
# includes that include each other
task: t
robot: panda
templates:
  a: {include: includes/cycle_a.yaml}
stages:
  - current_state: start
