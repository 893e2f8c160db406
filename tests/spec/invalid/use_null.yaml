# expect: 9:9: stages[1].use: expected a string, got nothing (null)
# use needs a template name
task: t
robot: panda
templates:
  module: {noop: n}
stages:
  - current_state: start
  - use:
