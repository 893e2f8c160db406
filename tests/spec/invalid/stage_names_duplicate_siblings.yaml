# expect: 16:15: stages[2].stages[1]: stage name 'approach' is already used by its sibling at line 15; give the stages of a container distinct names
# expect: 17:11: stages[3]: stage name 'start' is already used by its sibling at line 11; give the stages of a container distinct names
# expect: 19:52: stages[4].stages[2]: stage name 'twice' is already used by its sibling at line 19, column 38; give the stages of a container distinct names
# sibling stages need distinct names, so that a stage path names one stage; a use:
# without a name takes its template's name; stages of different parents may share one
task: t
robot: panda
templates:
  twice: {noop: twice}
stages:
  - current_state: start
  - noop: approach
  - serial: pick
    stages:
      - noop: approach
      - noop: approach
  - noop: start
  - serial: place
    stages: [{noop: approach}, {use: twice}, {use: twice}, {use: twice, name: other}]
