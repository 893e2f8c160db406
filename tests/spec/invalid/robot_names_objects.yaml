# expect: 14:21: scene.objects.bottle.pose.frame: unknown frame 'tabel' (did you mean 'table'?)
# expect: 22:22: stages[1].attach.object: unknown object 'botle' (did you mean 'bottle'?)
# expect: 23:50: stages[1].allow_collisions.with[1]: unknown object, link, group or end effector 'tabl' (did you mean 'table'?)
# expect: 27:24: stages[2].direction.frame: unknown subframe 'tipp' of 'bottle' (did you mean 'tip'?)
# expect: 31:24: stages[3].direction.frame: unknown frame 'bottel' (did you mean 'bottle'?)
# objects named by stages exist in the scene or are added by a modify_scene; frames resolve
task: t
robot: panda
scene:
  objects:
    table: {box: [0.4, 0.5, 0.1], pose: {xyz: [0.5, 0, -0.05]}}
    bottle:
      cylinder: {radius: 0.03, height: 0.2}
      pose: {frame: tabel, xyz: [0, 0, 0.15]}
      subframes: {tip: {xyz: [0, 0, 0.1]}}
planners:
  p: {cartesian: {}}
stages:
  - current_state: start
  - modify_scene: edit
    add: {box: {box: [0.1, 0.1, 0.1]}}
    attach: {object: botle, link: panda_link8}
    allow_collisions: {object: box, with: [hand, tabl]}
  - move_relative: up
    planner: p
    group: panda_arm
    direction: {frame: bottle/tipp, linear: [0, 0, 0.1]}
  - move_relative: down
    planner: p
    group: panda_arm
    direction: {frame: bottel, linear: [0, 0, -0.1]}
