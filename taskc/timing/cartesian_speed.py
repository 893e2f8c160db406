"""Slow a timed trajectory so that one link's Cartesian speed keeps a limit (MoveIt's).

MoveIt's ``limitMaxCartesianLinkSpeed`` (used by MTC's planners when
``max_cartesian_speed`` is set) measures the link's speed between consecutive
waypoints (the distance its origin travels over the time between them) and
stretches time where it is too fast. taskc stretches the whole trajectory by
one factor, the peak over the limit: the velocity profile keeps its shape
(rest to rest, continuous, within the joint limits, which only get further
away), and the peak speed between waypoints is then exactly the limit.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from taskc.robot.model import RobotModel
from taskc.robot.trajectory import CartesianSpeedLimit, JointTrajectory

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

__all__ = ["limit_cartesian_speed", "link_speeds"]


def link_speeds(
    robot: RobotModel,
    base: FloatArray,
    joint_indices: IntArray,
    positions: FloatArray,
    times: FloatArray,
    link: str,
) -> FloatArray:
    """The link origin's mean speed (m/s) between consecutive waypoints, shape ``(N - 1,)``.

    Args:
        robot: The robot.
        base: A full state; the joints the trajectory does not move keep its values.
        joint_indices: State-vector indices of the trajectory's columns.
        positions: Waypoints ``(N, dof)``.
        times: Their times ``(N,)``.
        link: The link.
    """
    q = np.array(base, dtype=float)
    points = []
    for row in np.atleast_2d(positions):
        q[joint_indices] = row
        points.append(robot.fk(q, link).translation)
    xyz = np.asarray(points)
    dt = np.diff(np.asarray(times, dtype=float))
    return np.linalg.norm(np.diff(xyz, axis=0), axis=1) / np.maximum(dt, 1e-12)


def limit_cartesian_speed(
    robot: RobotModel,
    base: FloatArray,
    joint_indices: IntArray,
    trajectory: JointTrajectory,
    link: str,
    max_speed: float,
) -> JointTrajectory:
    """``trajectory`` slowed uniformly so that ``link`` moves at most ``max_speed`` m/s.

    Scaling time by ``k`` divides velocities by ``k`` and accelerations by
    ``k²``. The result records the limit (:attr:`JointTrajectory.speed_limit`),
    also when it was already kept.

    Raises:
        ValueError: ``max_speed`` is not positive, or the trajectory is untimed.
    """
    if not max_speed > 0:
        raise ValueError(f"max_cartesian_speed must be positive, got {max_speed}")
    if trajectory.times is None:
        raise ValueError("the trajectory is not time-parameterized")
    limit = CartesianSpeedLimit(link, float(max_speed))
    if trajectory.num_points < 2:
        return replace(trajectory, speed_limit=limit)
    speeds = link_speeds(robot, base, joint_indices, trajectory.positions, trajectory.times, link)
    k = max(1.0, float(speeds.max()) / max_speed)
    if k == 1.0:
        return replace(trajectory, speed_limit=limit)
    return replace(
        trajectory,
        times=trajectory.times * k,
        velocities=None if trajectory.velocities is None else trajectory.velocities / k,
        accelerations=None if trajectory.accelerations is None else trajectory.accelerations / k**2,
        speed_limit=limit,
    )
