# expect: 3:11: invalid YAML: mapping values are not allowed here
# a second colon on one line
task: pick: place
robot: panda
