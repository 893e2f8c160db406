# expect: 9:36: scene.objects.box.pose.quat: expected 4 numbers [x, y, z, w], got 3
# quat has four components [x, y, z, w]
task: t
robot: panda
scene:
  objects:
    box:
      box: [0.1, 0.1, 0.1]
      pose: {xyz: [0, 0, 0], quat: [0, 0, 1]}
stages:
  - current_state: start
