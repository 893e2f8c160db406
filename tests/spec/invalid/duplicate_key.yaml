# expect: 5:1: robot: duplicate key 'robot' (first defined at line 4)
# the same key twice in a mapping
task: t
robot: panda
robot: ur5
stages:
  - current_state: start
