# expect: 7:1: invalid YAML: expected ',' or ']', but got '<stream end>' (while parsing a flow sequence at line 5, column 9)
# a flow sequence that is never closed
task: t
robot: panda
stages: [{current_state: start}

