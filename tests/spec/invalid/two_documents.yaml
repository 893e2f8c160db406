# expect: 6:1: invalid YAML: expected a single document in the stream, but found another document
# one task per file
task: a
robot: panda
stages: [{current_state: s}]
---
task: b
