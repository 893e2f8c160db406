"""Velocity and acceleration limit checks of timed joint trajectories."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from taskc.robot.trajectory import JointTrajectory

FloatArray = NDArray[np.float64]

#: Relative tolerance of every limit check: a timed trajectory passes when
#: ``|velocity| <= limit * (1 + LIMIT_MARGIN)`` (the same for acceleration) at
#: every sample. TOPPRA enforces the limits only at its gridpoints; taskc then
#: checks the profile densely (several samples per grid interval) and slows it
#: down until those samples are within the limits, so what remains is the
#: variation between dense samples, far below this margin (see
#: ``tests/timing``).
LIMIT_MARGIN = 0.01


def limit_vector(limits: ArrayLike, dof: int, what: str) -> FloatArray:
    """``limits`` as a ``(dof,)`` array (a scalar applies to every joint).

    Raises:
        ValueError: Wrong length, or a negative or non-finite limit.
    """
    array = np.asarray(limits, dtype=float)
    if array.ndim == 0:
        array = np.full(dof, float(array))
    array = array.reshape(-1)
    if array.shape != (dof,):
        raise ValueError(f"{what} limits have {array.size} values for {dof} joints")
    if not np.all(np.isfinite(array)) or np.any(array < 0):
        raise ValueError(f"{what} limits must be finite and non-negative, got {array.tolist()}")
    return array


def check_limits(
    traj: JointTrajectory,
    velocity_limits: ArrayLike,
    acceleration_limits: ArrayLike,
    margin: float = LIMIT_MARGIN,
) -> list[str]:
    """Describe every way a timed trajectory breaks its limits; empty when it is fine.

    Checks that times exist, are finite and strictly increasing, and that the
    stored velocities and accelerations stay within ``limit * (1 + margin)``.
    When velocities or accelerations are not stored, they are estimated from
    the positions by finite differences (coarser; a waypoint-only trajectory
    cannot be checked better). For each joint only the worst sample is
    reported.

    Args:
        traj: The trajectory; must be time-parameterized.
        velocity_limits: rad/s (m/s) per joint, or one value for all.
        acceleration_limits: rad/s² (m/s²) per joint, or one value for all.
        margin: Relative tolerance above the limits.

    Returns:
        Human-readable violations, e.g. ``"joint 'j2' velocity 2.31 at t=0.520 s
        exceeds the limit 2.175 (+1%)"``.
    """
    dof = len(traj.joint_names)
    vmax = limit_vector(velocity_limits, dof, "velocity")
    amax = limit_vector(acceleration_limits, dof, "acceleration")
    if traj.times is None:
        return ["trajectory is not time-parameterized"]
    times = traj.times
    n = traj.num_points
    if times.shape != (n,):
        return [f"{times.size} times for {n} points"]
    if not np.all(np.isfinite(times)):
        return ["times are not finite"]
    problems: list[str] = []
    steps = np.diff(times)
    if np.any(steps <= 0):
        i = int(np.argmax(steps <= 0)) + 1
        problems.append(f"times are not strictly increasing at point {i} (t={times[i]:.6g} s)")
        return problems
    vel = traj.velocities
    acc = traj.accelerations
    if vel is None and n > 1:
        vel = np.gradient(traj.positions, times, axis=0)
    if acc is None and n > 2 and vel is not None:
        acc = np.gradient(vel, times, axis=0)
    for kind, values, limit in (("velocity", vel, vmax), ("acceleration", acc, amax)):
        if values is None:
            continue
        if values.shape != traj.positions.shape:
            problems.append(
                f"{kind} array has shape {values.shape}, expected {traj.positions.shape}"
            )
            continue
        if not np.all(np.isfinite(values)):
            problems.append(f"{kind} values are not finite")
            continue
        magnitude = np.abs(values)
        for j, name in enumerate(traj.joint_names):
            i = int(np.argmax(magnitude[:, j]))
            if magnitude[i, j] > limit[j] * (1.0 + margin):
                problems.append(
                    f"joint '{name}' {kind} {values[i, j]:.4g} at t={times[i]:.3f} s "
                    f"exceeds the limit {limit[j]:.4g} (+{margin:.0%})"
                )
    return problems
