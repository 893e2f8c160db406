<?xml version="1.0"?>
<package format="3">
  <name>mini_description</name>
  <version>0.1.0</version>
  <description>A 5-joint test arm with a two-finger gripper (taskc test data).</description>
  <maintainer email="taskc@example.org">taskc</maintainer>
  <license>BSD-3-Clause</license>
</package>
