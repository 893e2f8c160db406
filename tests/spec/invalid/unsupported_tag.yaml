# expect: 3:7: task: unsupported YAML tag '!!python/object:os.system'
# PyYAML python tags are not data
task: !!python/object:os.system echo
robot: panda
stages:
  - current_state: start
