# expect: 10:10: properties.group: unknown group 'panda_armm' (did you mean 'panda_arm'?)
# expect: 11:8: properties.eef: unknown end effector 'hnd' (did you mean 'hand'?)
# expect: 12:20: properties.ik_frame.link: unknown link or object 'panda_lnk8' (did you mean 'panda_link8'?)
# expect: 21:15: stages[1].ik_frame: unknown link or object 'panda_hnd' (did you mean 'panda_hand'?)
# expect: 23:37: stages[2].planners.hands: unknown group 'hands' (did you mean 'hand'?)
# groups, end effectors and links are checked against the robot, with suggestions
task: t
robot: panda
properties:
  group: panda_armm
  eef: hnd
  ik_frame: {link: panda_lnk8, xyz: [0, 0, 0.1]}
planners:
  p: {ompl: RRTConnect}
stages:
  - current_state: start
  - move_to: home
    planner: p
    group: panda_arm
    goal: ready
    ik_frame: panda_hnd
  - connect: c
    planners: {panda_arm: p, hands: p}
  - compute_ik: ik
    stage:
      generate_pose: pose
      pose: {frame: panda_link8}
      monitor: start
