"""Robots: configs over URDFs, planning groups, end effectors, named states, FK and IK.

The public API the scene, solver and stage layers build on::

    robot = load_robot("panda")          # or a path to a config .yaml
    q = robot.state("ready")             # named states and/or {joint: value} maps
    pose = robot.fk(q, "panda_link8")    # pinocchio.SE3
    solutions = solve_ik(robot, "panda_arm", "panda_link8", target, rng=rng)

The names are loaded on first use, so that importing a light submodule such as
``taskc.robot.trajectory`` does not import Pinocchio.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from taskc.robot.ik import solution_distance, solve_ik
    from taskc.robot.loader import bundled_robots, clear_cache, load_robot
    from taskc.robot.model import (
        EndEffector,
        Group,
        MimicJoint,
        NamedState,
        RobotModel,
        ToolFrame,
    )

_WHERE = {
    "solution_distance": "taskc.robot.ik",
    "solve_ik": "taskc.robot.ik",
    "bundled_robots": "taskc.robot.loader",
    "clear_cache": "taskc.robot.loader",
    "load_robot": "taskc.robot.loader",
    "EndEffector": "taskc.robot.model",
    "Group": "taskc.robot.model",
    "MimicJoint": "taskc.robot.model",
    "NamedState": "taskc.robot.model",
    "RobotModel": "taskc.robot.model",
    "ToolFrame": "taskc.robot.model",
}

__all__ = [
    "EndEffector",
    "Group",
    "MimicJoint",
    "NamedState",
    "RobotModel",
    "ToolFrame",
    "bundled_robots",
    "clear_cache",
    "load_robot",
    "solution_distance",
    "solve_ik",
]


def __getattr__(name: str) -> Any:
    module = _WHERE.get(name)
    if module is None:
        raise AttributeError(f"module 'taskc.robot' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value
