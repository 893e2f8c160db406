"""taskc: task-level motion planning for robot manipulation from YAML task trees."""

__version__ = "0.1.0"
