# expect: 6:19: templates.pick: cannot include 'templates/nope.yaml': no such file
# a template file that does not exist
task: t
robot: panda
templates:
  pick: {include: templates/nope.yaml}
stages:
  - use: pick
