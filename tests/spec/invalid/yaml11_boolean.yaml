# expect: 7:24: stages[0].ignore_collisions: expected true or false, got 'yes'
# YAML 1.1 yes/no are strings in taskc (YAML 1.2)
task: t
robot: panda
stages:
  - fixed_state: start
    ignore_collisions: yes
