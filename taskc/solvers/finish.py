"""Turn a solver's geometric path into a result: TOPPRA timing, then the dense re-check.

Shared by every solver, so that no trajectory leaves ``taskc.solvers`` untimed
or unchecked. TOPPRA times a spline that may leave the planner's polyline by
up to ``path_tolerance``; the returned trajectory samples that spline (its
waypoints at most ``max_waypoint_step`` apart, with the profile's velocities
and accelerations), and it is this trajectory, read as the polyline through
its waypoints, that the dense re-check accepts. When the check fails but the
planner's own polyline is valid, the path is timed again with a ten times
tighter tolerance (twice at most) before giving up.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from taskc.robot.model import RobotModel
from taskc.robot.trajectory import JointTrajectory
from taskc.scene import PlanningScene
from taskc.solvers.base import (
    FloatArray,
    IntArray,
    PlannerSettings,
    SolverMarker,
    SolverResult,
    expand_positions,
)
from taskc.solvers.constraints import (
    BoundPathConstraint,
    full_state_problem,
    resolved_constraints,
)
from taskc.solvers.dense_check import DenseCheck, check_states, check_trajectory
from taskc.timing import TimingResult, time_parameterize
from taskc.timing.cartesian_speed import limit_cartesian_speed

#: Default largest deviation (rad or m, any joint) of the timed spline from the path.
PATH_TOLERANCE = 0.01

#: Default largest joint step (rad or m) between the waypoints of a returned trajectory.
MAX_WAYPOINT_STEP = 0.05

#: Rounds of :func:`resample` (each splits the intervals that are still too long).
RESAMPLE_ROUNDS = 6

#: Tighter tolerances tried when the timed trajectory fails the dense re-check.
RETRY_FACTORS = (0.1, 0.01)


def finish_path(
    scene: PlanningScene,
    group: str,
    path: FloatArray,
    settings: PlannerSettings,
    t_start: float,
    *,
    success: bool = True,
    comment: str = "",
    fraction: float = 1.0,
    path_tolerance: float = PATH_TOLERANCE,
    markers: tuple[SolverMarker, ...] = (),
    constraints: Sequence[BoundPathConstraint] = (),
    max_waypoint_step: float = MAX_WAYPOINT_STEP,
) -> SolverResult:
    """Time ``path`` (group positions ``(N, dof)``) and re-check it densely in ``scene``.

    Args:
        scene: The start scene; ``path[0]`` must be its group state.
        group: The planning group (the path's columns are its joints).
        path: The geometric path.
        settings: Scaling factors and the dense-check step.
        t_start: ``time.perf_counter()`` at the start of the request.
        success: Whether the request was met (False for a partial path, which
            is still timed and checked so that it can be shown).
        comment: The result's comment when nothing goes wrong.
        fraction: The achieved fraction to report.
        path_tolerance: Largest joint deviation of the timed spline from ``path``.
        markers: Markers to report.
        constraints: Path constraints (bound in ``scene``) every densely checked
            state keeps; the returned trajectory records them.
        max_waypoint_step: Largest joint step (rad or m) between output waypoints.

    Returns:
        The result; a failure with the reason when timing or the check fails.
    """
    robot = scene.robot
    assert isinstance(robot, RobotModel)
    spec = robot.group(group)
    idx = np.asarray(spec.joint_indices)
    path = np.atleast_2d(np.asarray(path, dtype=float))
    traj = JointTrajectory(spec.joint_names, path)
    start_state = np.array(scene.q, dtype=float)
    extra = full_state_problem(constraints, idx)

    def result(
        ok: bool,
        trajectory: JointTrajectory | None,
        text: str,
        achieved: float,
        shown: tuple[SolverMarker, ...],
    ) -> SolverResult:
        return SolverResult(
            success=ok,
            trajectory=trajectory,
            comment=text,
            group=group,
            joint_indices=idx,
            start_state=start_state,
            fraction=achieved,
            markers=shown,
            planning_time_s=time.perf_counter() - t_start,
        )

    polyline: DenseCheck | None = None
    check: DenseCheck | None = None
    for factor in (1.0, *RETRY_FACTORS):
        timing = _time(robot, traj, idx, settings, path_tolerance * factor)
        if not timing.success:
            return result(
                False, None, f"time parameterization failed: {timing.comment}", 0.0, markers
            )
        timed = speed_limited(
            robot, start_state, group, resample(timing, max_waypoint_step), settings
        )
        check = check_trajectory(
            scene,
            timed.positions,
            idx,
            times=timed.times,
            max_link_step=settings.max_link_step,
            extra=extra,
        )
        if check.ok:
            timed = with_constraints(timed, constraints)
            return result(success, timed, comment, fraction, markers)
        if polyline is None:
            polyline = check_states(
                scene,
                expand_positions(scene.q, idx, path),
                max_link_step=settings.max_link_step,
                extra=extra,
            )
            if not polyline.ok:
                check = polyline
                break
    assert check is not None
    what = "path" if check is polyline else "time-parameterized trajectory"
    comment = f"dense re-check of the {what} failed: {check.comment}"
    return result(False, None, comment, 0.0, (*markers, *contact_markers(check)))


def with_constraints(
    trajectory: JointTrajectory, constraints: Sequence[BoundPathConstraint]
) -> JointTrajectory:
    """``trajectory`` recording the path constraints it was checked against (resolved)."""
    if not constraints:
        return trajectory
    return replace(trajectory, path_constraints=resolved_constraints(constraints))


def speed_limited(
    robot: RobotModel,
    base: FloatArray,
    group: str,
    trajectory: JointTrajectory,
    settings: PlannerSettings,
) -> JointTrajectory:
    """``trajectory`` slowed to the settings' ``max_cartesian_speed`` (if set) of its link.

    The link is ``cartesian_speed_limited_link``, else the group's tip link (MoveIt's
    default: the group's last link).
    """
    if settings.max_cartesian_speed <= 0:
        return trajectory
    spec = robot.group(group)
    link = settings.cartesian_speed_limited_link or spec.tip_link or spec.links[-1]
    idx = np.asarray(spec.joint_indices)
    return limit_cartesian_speed(robot, base, idx, trajectory, link, settings.max_cartesian_speed)


def resample(timing: TimingResult, max_step: float) -> JointTrajectory:
    """The timed trajectory with waypoints added (from its profile) every ``max_step``.

    Keeps TOPPRA's waypoints and inserts samples of the time profile in every
    interval where a joint moves more than ``max_step``, so that the polyline
    through the waypoints follows the profile closely.
    """
    traj = timing.trajectory
    if timing.profile is None or traj.times is None or traj.num_points < 2:
        return traj
    times = traj.times
    q = traj.positions
    sampled: tuple[FloatArray, FloatArray, FloatArray] | None = None
    for _ in range(RESAMPLE_ROUNDS):
        spans = np.abs(np.diff(q, axis=0)).max(axis=1)
        counts = np.maximum(1, np.ceil(spans / max_step - 1e-9)).astype(np.int64)
        if np.all(counts == 1):
            break
        # Interval k gets times[k] + (times[k + 1] - times[k]) * j / counts[k], j < counts[k].
        interval = np.repeat(np.arange(len(counts)), counts)
        j = np.arange(len(interval)) - np.repeat(np.cumsum(counts) - counts, counts)
        step = (times[1:] - times[:-1])[interval] * j / counts[interval]
        times = np.concatenate([times[interval] + step, times[-1:]])
        sampled = timing.sample(times)
        q = sampled[0]
    if sampled is None:
        return traj
    q, qd, qdd = sampled
    keep = np.searchsorted(times, traj.times)
    q[keep] = traj.positions
    if traj.velocities is not None:
        qd[keep] = traj.velocities
    if traj.accelerations is not None:
        qdd[keep] = traj.accelerations
    return JointTrajectory(traj.joint_names, q, times, qd, qdd)


def contact_markers(check: DenseCheck) -> tuple[SolverMarker, ...]:
    """One ``contact`` marker per colliding pair of a failed check."""
    state = [] if check.state is None else check.state.tolist()
    return tuple(
        SolverMarker("contact", "colliding pair", {"pair": pair, "state": state})
        for pair in check.pairs
    )


def failure(
    scene: PlanningScene,
    group: str,
    comment: str,
    t_start: float,
    *,
    markers: tuple[SolverMarker, ...] = (),
) -> SolverResult:
    """A failure without a trajectory."""
    robot = scene.robot
    assert isinstance(robot, RobotModel)
    idx = np.asarray(robot.group(group).joint_indices)
    return SolverResult(
        False,
        None,
        comment,
        group=group,
        joint_indices=idx,
        start_state=np.array(scene.q, dtype=float),
        fraction=0.0,
        markers=markers,
        planning_time_s=time.perf_counter() - t_start,
    )


def pair_markers(pairs: list[tuple[str, str]], state: FloatArray) -> tuple[SolverMarker, ...]:
    """Contact markers for colliding pairs at a full state."""
    return tuple(
        SolverMarker("contact", "colliding pair", {"pair": p, "state": state.tolist()})
        for p in pairs
    )


def _time(
    robot: RobotModel,
    traj: JointTrajectory,
    idx: IntArray,
    settings: PlannerSettings,
    path_tolerance: float,
) -> TimingResult:
    return time_parameterize(
        traj,
        robot.velocity_limits[idx],
        robot.acceleration_limits[idx],
        settings.max_velocity_scaling_factor,
        settings.max_acceleration_scaling_factor,
        path_tolerance=path_tolerance,
    )
