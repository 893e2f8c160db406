# expect: includes/bad_template.yaml:3:5: templates.pick.stages[0]: missing required key 'planner'
# expect: includes/bad_template.yaml:4:5: templates.pick.stages[0].plannr: unknown key 'plannr' (did you mean 'planner'?)
# errors inside an included template are located in that file
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
templates:
  pick: {include: includes/bad_template.yaml}
stages:
  - current_state: start
  - use: pick
