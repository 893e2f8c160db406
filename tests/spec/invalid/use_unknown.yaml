# expect: 7:3: templates.module: template uses itself: module -> module
# expect: 13:10: stages[1].use: unknown template 'modul' (did you mean 'module'?)
# use names a defined template; templates cannot use themselves
task: t
robot: panda
templates:
  module:
    serial: cartesian path
    stages:
      - use: module
stages:
  - current_state: start
  - use: modul
