# expect: 12:5: stages[1]: missing required key 'stage'
# expect: 14:5: stages[2]: missing required key 'stage'
# expect: 15:5: stages[2].stages: unknown key 'stages' (did you mean 'stage'?)
# wrappers need exactly one stage
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - compute_ik: ik
    max_ik_solutions: 4
  - compute_ik: ik2
    stages:
      - generate_pose: gp
        monitor: start
        pose: {xyz: [0, 0, 0.2]}
