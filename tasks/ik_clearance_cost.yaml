# yaml-language-server: $schema=../schemas/task.schema.json
#
# MoveIt Task Constructor's "ik_clearance_cost" demo (demo/src/ik_clearance_cost.cpp)
# on the Panda: with the arm "extended" under a spherical obstacle, solve IK for one
# hand pose (0.3, 0, 0.35), rotated pi about y, up to 100 times and rank the solutions
# by the clearance cost 1 / (distance to the world + 1e-5): the solution farthest from
# the obstacle comes first.
# Deviations: none in the tree (cumulative: false and with_world: true are the demo's
# defaults). taskc bounds the IK search per target by a number of attempts, the 1 s
# timeout being a safety net, so fewer than 100 distinct solutions (0.1 rad apart)
# come back than MTC finds in 1 s; the ranking is the same.
# Resolved interfaces: GEN.
task: clearance IK
robot: panda
scene:
  objects:
    obstacle:
      sphere: {radius: 0.1}
      pose: {frame: world, xyz: [0, 0, 0.85]}
start: extended
stages:
  - compute_ik: IK
    group: panda_arm
    timeout: 1.0
    max_ik_solutions: 100
    target_pose:                            # Translation(0.3, 0, 0.35) * AngleAxis(pi, Y)
      frame: world
      xyz: [0.3, 0, 0.35]
      quat: [0, 1, 0, 0]
    cost: {clearance: {cumulative: false, with_world: true}}
    stage:
      fixed_state: start
      ignore_collisions: true
