# expect: 6:1: invalid YAML: found character '\t' that cannot start any token (while scanning for the next token)
# a tab used for indentation
task: t
robot: panda
stages:
	- current_state: start
