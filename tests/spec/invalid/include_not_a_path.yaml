# expect: 6:19: templates.pick.include: include needs a file path (a string)
# include takes a file path
task: t
robot: panda
templates:
  pick: {include: 5}
stages:
  - current_state: start
