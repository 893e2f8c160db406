# expect: 5:9: stages: must not be empty (expected at least 1 item)
# the root needs at least one stage
task: t
robot: panda
stages: []
