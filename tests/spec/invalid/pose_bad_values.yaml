# expect: 11:21: scene.objects.box.pose.frame: expected a string, got 3
# expect: 11:30: scene.objects.box.pose.xyz[0]: expected a number, got 'a'
# expect: 11:40: scene.objects.box.pose.position: unknown key 'position'; valid: frame, quat, rpy, xyz
# pose components are numbers; frames are names
task: t
robot: panda
scene:
  objects:
    box:
      box: [0.1, 0.1, 0.1]
      pose: {frame: 3, xyz: [a, 0, 0], position: [0, 0, 0]}
stages:
  - current_state: start
