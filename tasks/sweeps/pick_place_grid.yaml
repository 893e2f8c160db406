# A grid of object positions for tasks/pick_place_param.yaml: 4 x 3 = 12 variants.
# x = 1.2 m is beyond the Panda's reach, so those variants have no solution and
# their results name the failing stage (the grasp pose IK).
#   taskc batch tasks/sweeps/pick_place_grid.yaml --out runs/grid --jobs 2
task: ../pick_place_param.yaml
seed: 1
max_solutions: 1
timeout: 30
grid:
  object_x: [0.4, 0.5, 0.6, 1.2]
  object_y: [-0.3, -0.15, 0.0]
