# expect: 15:15: stages[1].ik_frame: expected a link name or {link, xyz, rpy}, got 5
# expect: 19:15: stages[2].ik_frame: missing required key 'link'
# expect: 19:16: stages[2].ik_frame.frame: unknown key 'frame'; valid: link, quat, rpy, xyz
# ik_frame is a link or {link, xyz, rpy}
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
  - move_to: home
    planner: sampling
    goal: ready
    ik_frame: 5
  - move_to: home2
    planner: sampling
    goal: ready
    ik_frame: {frame: panda_link8, xyz: [0, 0, 0.1]}
