# expect: 22:20: stages[3].stages[0].stage.monitor: unknown monitored stage 'open hnd' (did you mean 'open hand'?)
# expect: 31:20: stages[5].stages[0].stage.monitor: cannot monitor 'place': it contains this stage, so it has no solution before this generator produces one
# a monitored stage must exist, and a generator cannot monitor its own container
task: t
robot: panda
planners:
  p: {joint_interpolation: {}}
stages:
  - current_state: start
  - move_to: open hand
    planner: p
    group: hand
    goal: open
  - connect: c
    planners: {panda_arm: p}
  - serial: pick
    stages:
      - compute_ik: ik
        stage:
          generate_pose: pose
          pose: {frame: panda_link8}
          monitor: open hnd
  - connect: c2
    planners: {panda_arm: p}
  - serial: place
    stages:
      - compute_ik: ik
        stage:
          generate_pose: pose
          pose: {frame: panda_link8}
          monitor: place
