# expect: 5:1: missing required key 'robot'
# expect: 5:1: missing required key 'stages'
# expect: 5:1: missing required key 'task'
# task, robot and stages are required
scene:
  objects: {}
