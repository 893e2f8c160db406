# expect: 9:35: scene.objects.box.pose.rpy: expected 3 numbers [roll, pitch, yaw], got 2
# rpy has three angles
task: t
robot: panda
scene:
  objects:
    box:
      box: [0.1, 0.1, 0.1]
      pose: {xyz: [0, 0, 0], rpy: [0, 1.57]}
stages:
  - current_state: start
