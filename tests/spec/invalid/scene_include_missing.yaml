# expect: 5:8: scene: cannot include 'scenes/nope.yaml': no such file
# a scene file that does not exist
task: t
robot: panda
scene: scenes/nope.yaml
stages:
  - current_state: start
