"""User-facing descriptions of why a single robot state is unusable (limits, collisions)."""

from __future__ import annotations

import numpy as np

from taskc.robot.model import RobotModel
from taskc.scene import PlanningScene
from taskc.solvers.base import FloatArray, IntArray

#: Joint values may exceed a limit by this much (rad or m) and still count as within it.
BOUNDS_TOLERANCE = 1e-9


def bounds_problem(robot: RobotModel, q: FloatArray, joint_indices: IntArray) -> str:
    """``"panda_joint4 = 0.5 > -0.0698 (upper limit)"`` for the first joint out of bounds, or ""."""
    for i in joint_indices:
        value = float(q[i])
        if value < robot.lower[i] - BOUNDS_TOLERANCE:
            return f"{robot.joint_names[i]} = {value:.4g} < {robot.lower[i]:.4g} (lower limit)"
        if value > robot.upper[i] + BOUNDS_TOLERANCE:
            return f"{robot.joint_names[i]} = {value:.4g} > {robot.upper[i]:.4g} (upper limit)"
    return ""


def pairs_text(pairs: list[tuple[str, str]]) -> str:
    """``"panda_hand - obstacle, panda_link7 - obstacle"``."""
    return ", ".join(f"{a} - {b}" for a, b in pairs) or "unknown pair"


def state_problem(scene: PlanningScene, q: FloatArray, joint_indices: IntArray) -> str:
    """``"is out of bounds: ..."`` or ``"is in collision: a - b"`` or "" for a usable state."""
    robot = scene.robot
    assert isinstance(robot, RobotModel)
    where = bounds_problem(robot, q, joint_indices)
    if where:
        return f"is out of bounds: {where}"
    if not scene.is_valid(np.asarray(q, dtype=float)):
        return f"is in collision: {pairs_text(scene.colliding_pairs(q))}"
    return ""


def robot_of(scene: PlanningScene) -> RobotModel:
    """The scene's robot as a :class:`~taskc.robot.model.RobotModel`."""
    robot = scene.robot
    assert isinstance(robot, RobotModel)
    return robot


def full_state(robot: RobotModel, q: FloatArray) -> FloatArray:
    """``q`` as a full state vector.

    Raises:
        ValueError: ``q`` does not have one value per state variable.
    """
    state = np.asarray(q, dtype=float).reshape(-1)
    if state.shape != (robot.nq,):
        raise ValueError(f"a goal state needs {robot.nq} values (the full robot), got {state.size}")
    return state
