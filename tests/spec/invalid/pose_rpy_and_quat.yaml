# expect: 9:52: scene.objects.box.pose.quat: give the rotation as rpy or as quat, not both
# a rotation is rpy or quat, not both
task: t
robot: panda
scene:
  objects:
    box:
      box: [0.1, 0.1, 0.1]
      pose: {xyz: [0, 0, 0], rpy: [0, 0, 0], quat: [0, 0, 0, 1]}
stages:
  - current_state: start
