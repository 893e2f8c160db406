# expect: 10:10: plugins: 'my-package.stages' is not a Python module name (e.g. my_package.stages)
# plugins are Python module names
task: t
robot: panda
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {}}
stages:
  - current_state: start
plugins: [my-package.stages]
