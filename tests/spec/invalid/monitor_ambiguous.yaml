# expect: 27:16: stages[4].stage.monitor: monitored stage 'open hand' is ambiguous: it matches 'a/open hand', 'b/open hand'; write the path from the task's root
# a monitored stage reference must name exactly one stage
task: t
robot: panda
planners:
  p: {joint_interpolation: {}}
stages:
  - current_state: start
  - serial: a
    stages:
      - move_to: open hand
        planner: p
        group: hand
        goal: open
  - serial: b
    stages:
      - move_to: open hand
        planner: p
        group: hand
        goal: open
  - connect: c
    planners: {panda_arm: p}
  - compute_ik: ik
    stage:
      generate_pose: pose
      pose: {frame: panda_link8}
      monitor: open hand
