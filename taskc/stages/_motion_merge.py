"""Connect's helpers: why two scenes cannot be connected, and merging group trajectories."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from taskc.robot.model import RobotModel
from taskc.robot.trajectory import JointTrajectory
from taskc.scene import PlanningScene
from taskc.solvers.base import PlannerSettings, Solver
from taskc.solvers.constraints import (
    PathConstraintSpec,
    bind_constraints,
    full_state_problem,
)
from taskc.solvers.dense_check import DenseCheck, check_trajectory
from taskc.solvers.finish import MAX_WAYPOINT_STEP, PATH_TOLERANCE, resample, with_constraints
from taskc.timing import time_parameterize

__all__ = ["MergedPaths", "incompatibility", "merge_parallel", "merge_paths"]


def incompatibility(
    a: PlanningScene, b: PlanningScene, planned: Iterable[int], tolerance: float
) -> str:
    """Why a Connect stage cannot join scene ``a`` to scene ``b``, or ``""`` if it can.

    MTC's rule: the same world objects at the same poses, the same attached
    objects on the same links, and every joint outside ``planned`` (state
    indices) equal within ``tolerance``.
    """
    if a.robot is not b.robot:
        return "the scenes belong to different robots"
    if not a.is_compatible(b):
        return _scene_difference(a, b) or "the scenes' objects differ"
    robot = a.robot
    if not isinstance(robot, RobotModel):
        return ""
    moved = set(planned)
    qa, qb = np.asarray(a.q), np.asarray(b.q)
    for i, name in enumerate(robot.joint_names):
        if i not in moved and abs(float(qa[i]) - float(qb[i])) > tolerance:
            return (
                f"joint {name} differs ({float(qa[i]):.4g} vs {float(qb[i]):.4g}) and no "
                "planned group moves it: add a planner for its group"
            )
    return ""


def _scene_difference(a: PlanningScene, b: PlanningScene) -> str:
    for name in sorted(set(a.objects) | set(b.objects)):
        if name not in b.objects:
            where = "is attached to the robot" if name in b.attached else "is missing"
            return f"object '{name}' is in the world at the start but {where} at the end"
        if name not in a.objects:
            where = "attached to the robot" if name in a.attached else "missing"
            return f"object '{name}' is {where} at the start but in the world at the end"
        oa, ob = a.objects[name], b.objects[name]
        if oa.shape != ob.shape:
            return f"object '{name}' has different shapes at the start and the end"
        if not oa.matches(ob):
            gap = float(np.linalg.norm(oa.pose.translation - ob.pose.translation))
            return (
                f"object '{name}' is at different poses at the start and the end "
                f"({gap:.3g} m apart)"
            )
    for name in sorted(set(a.attached) | set(b.attached)):
        if name not in b.attached or name not in a.attached:
            side = "start" if name in a.attached else "end"
            return f"object '{name}' is attached only at the {side}"
        ha, hb = a.attached[name], b.attached[name]
        if ha.link != hb.link:
            return (
                f"object '{name}' is attached to '{ha.link}' at the start, '{hb.link}' at the end"
            )
        if not ha.matches(hb):
            return f"object '{name}' is held at different poses at the start and the end"
    return ""


def merge_parallel(
    scene: PlanningScene,
    parts: Sequence[tuple[Solver, JointTrajectory]],
    path_constraints: Sequence[PathConstraintSpec] = (),
) -> tuple[JointTrajectory | None, str]:
    """Run the groups' paths in parallel as one trajectory, timed and densely re-checked.

    :func:`merge_paths` with the planners' settings.

    Returns:
        ``(trajectory over the union of joints, "")``, or ``(None, why not)``.
    """
    merged = merge_paths(
        scene, [t for _, t in parts], [s.settings for s, _ in parts], path_constraints
    )
    return merged.trajectory, merged.comment


@dataclass(frozen=True)
class MergedPaths:
    """The result of :func:`merge_paths`.

    Attributes:
        trajectory: The timed, checked merged trajectory, or None on failure.
        comment: Why it failed ("" on success).
        rejected: On a failed dense check, the timed trajectory that failed it.
        check: The dense check's verdict (None when timing failed first).
    """

    trajectory: JointTrajectory | None
    comment: str = ""
    rejected: JointTrajectory | None = None
    check: DenseCheck | None = None


def merge_paths(
    scene: PlanningScene,
    trajectories: Sequence[JointTrajectory],
    settings: Sequence[PlannerSettings],
    path_constraints: Sequence[PathConstraintSpec] = (),
) -> MergedPaths:
    """Run paths of disjoint joints in parallel as one trajectory, timed and densely re-checked.

    Each path is re-parameterized by its own fraction of joint-space length, so
    that all of them start and stop together; the union of their breakpoints is
    kept. The result is timed with TOPPRA (the tightest scaling factors of
    ``settings``) and checked in ``scene`` (the other joints at ``scene.q``)
    like every solver result, path constraints included. Its first and last
    waypoints are the paths' first and last waypoints exactly.
    """
    robot = scene.robot
    assert isinstance(robot, RobotModel)
    names: list[str] = []
    for traj in trajectories:
        names.extend(traj.joint_names)
    idx = np.array(sorted(robot.joint_index(n) for n in names), dtype=np.int64)
    ordered = tuple(robot.joint_names[i] for i in idx)
    fractions = [_fractions(traj.positions) for traj in trajectories]
    grid = np.unique(np.concatenate(fractions))
    path = np.zeros((len(grid), len(idx)))
    column = {int(i): k for k, i in enumerate(idx)}
    for traj, s in zip(trajectories, fractions, strict=True):
        cols = [column[robot.joint_index(n)] for n in traj.joint_names]
        for j, c in enumerate(cols):
            path[:, c] = np.interp(grid, s, traj.positions[:, j])
    timing = time_parameterize(
        JointTrajectory(ordered, path),
        robot.velocity_limits[idx],
        robot.acceleration_limits[idx],
        min(s.max_velocity_scaling_factor for s in settings),
        min(s.max_acceleration_scaling_factor for s in settings),
        path_tolerance=PATH_TOLERANCE,
    )
    if not timing.success:
        return MergedPaths(None, f"time parameterization failed: {timing.comment}")
    timed = resample(timing, MAX_WAYPOINT_STEP)
    positions = np.array(timed.positions)
    positions[0], positions[-1] = path[0], path[-1]
    timed = JointTrajectory(ordered, positions, timed.times, timed.velocities, timed.accelerations)
    bound = bind_constraints(path_constraints, scene, idx)
    check = check_trajectory(
        scene,
        timed.positions,
        idx,
        times=timed.times,
        max_link_step=min(s.max_link_step for s in settings),
        extra=full_state_problem(bound, idx),
    )
    if not check.ok:
        return MergedPaths(None, check.comment, timed, check)
    return MergedPaths(with_constraints(timed, bound), "", None, check)


def _fractions(positions: np.ndarray) -> np.ndarray:
    """Cumulative joint-space length of a path, normalized to [0, 1] (uniform if it is 0)."""
    steps = np.linalg.norm(np.diff(positions, axis=0), axis=1)
    total = float(steps.sum())
    if total <= 0.0:
        return np.linspace(0.0, 1.0, len(positions))
    s = np.concatenate([[0.0], np.cumsum(steps) / total])
    s[-1] = 1.0
    # strictly increasing for interpolation: duplicate waypoints get a tiny spread
    return np.maximum.accumulate(s + np.arange(len(s)) * 1e-12) / (1.0 + (len(s) - 1) * 1e-12)
