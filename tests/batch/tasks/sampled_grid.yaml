# 10 variants of sampled_param.yaml.
task: sampled_param.yaml
seed: 5
max_solutions: 1
timeout: 20
grid:
  pillar_x: [0.1, 0.12, 0.14, 0.16, 0.18]
  goal: [side, bent]
