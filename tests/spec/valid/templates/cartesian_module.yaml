serial: cartesian path
properties: {group: panda_arm}
stages:
  - move_relative: x +0.2
    planner: cartesian
    direction: {frame: world, linear: [0.2, 0, 0]}
  - move_relative: y -0.3
    planner: cartesian
    direction: {frame: world, linear: [0, -0.3, 0]}
  - move_relative: rz +45°
    planner: cartesian
    direction: {frame: world, angular: [0, 0, 0.785398]}
  - move_to: moveTo ready
    planner: interpolation
    goal: ready
