"""Exporting a solution to robot-side formats: ROS 2 trajectories, CSV, NumPy (docs/export.md)."""
