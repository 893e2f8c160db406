# yaml-language-server: $schema=../schemas/task.schema.json
#
# MoveIt Task Constructor's Python demo "properties.py" (demo/scripts): a PropertyMap
# holding values of any type, {prop1: "test", prop2: 21, prop3: a PoseStamped,
# prop4: 5.4} and then prop5 = 3, exposed to another map with
# exposeTo(other, ["prop2", "prop4"]). Here the task's properties are that map; keys
# that are no built-in property are user properties (any YAML value, typed by the
# first value). The container "other" holds the other map: its prop2 and prop4 are
# the task's (`{from_parent: NAME}` is exposeTo, and may rename: prop4_alias), and
# every stage below can read them (a plugin stage as self.properties["prop2"]).
# `taskc show` lists them.
# Deviations: the demo only builds property maps; here they sit on a task (the current
# state, then a no-op in "other") so that it plans. The pose is a taskc pose.
# Resolved interfaces: GEN FW.
task: properties
robot: panda
start: ready
properties:
  prop1: test
  prop2: 21
  prop3: {frame: world, xyz: [1.0, 2.0, 3.0], quat: [0, 0, 0, 1]}   # a PoseStamped
  prop4: 5.4
  prop5: 3
stages:
  - current_state: current state

  - serial: other
    properties:
      prop2: {from_parent: prop2}           # exposeTo(other, ["prop2", "prop4"])
      prop4: {from_parent: prop4}
      prop4_alias: {from_parent: prop4}     # exposeTo(other, "prop4", "prop4_alias")
    stages:
      - noop: read the properties
