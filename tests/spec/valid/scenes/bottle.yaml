objects:
  table: {box: [0.8, 1.0, 0.05], pose: {xyz: [0.6, 0, -0.025]}}
  bottle:
    cylinder: {radius: 0.03, height: 0.2}
    pose: {frame: world, xyz: [0.5, 0.2, 0.1], quat: [0, 0, 0.7071068, 0.7071068]}
    subframes:
      tip: {xyz: [0, 0, 0.1]}
  glass: {cylinder: {radius: 0.04, height: 0.1}, pose: {xyz: [0.5, -0.2, 0.05]}}
  ball: {sphere: {radius: 0.02}, pose: {xyz: [0.4, 0, 0.02], rpy: [0, 0, 1.57]}}
