# expect: 10:15: stages[1].stages[0]: stage name 'a/b' contains '/', which separates the names of a stage path (as in 'pick object/grasp pose IK'); use another character
# expect: 12:15: stages[1].stages[1]: stage name 'c/..' contains '/', which separates the names of a stage path (as in 'pick object/grasp pose IK'); use another character
# a '/' in a name would make 'pick/a/b' look like a path of three stages
task: t
robot: panda
stages:
  - current_state: start
  - serial: pick
    stages:
      - noop: a/b
      - use: t
        name: c/..
templates:
  t: {noop: x}
