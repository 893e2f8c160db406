# expect: 9:36: scene.objects.box.pose.quat: quat must be a unit quaternion [x, y, z, w]; its norm is 1.414
# quat must be a unit quaternion
task: t
robot: panda
scene:
  objects:
    box:
      box: [0.1, 0.1, 0.1]
      pose: {xyz: [0, 0, 0], quat: [0, 0, 1, 1]}
stages:
  - current_state: start
