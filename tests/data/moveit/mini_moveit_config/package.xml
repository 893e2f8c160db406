<?xml version="1.0"?>
<package format="3">
  <name>mini_moveit_config</name>
  <version>0.1.0</version>
  <description>MoveIt config of the mini arm (taskc test data).</description>
  <maintainer email="taskc@example.org">taskc</maintainer>
  <license>BSD-3-Clause</license>
  <exec_depend>mini_description</exec_depend>
</package>
