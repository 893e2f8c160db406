"""Checks of one timed motion on its own: times, position, velocity and acceleration limits.

Stored velocities and accelerations are checked as given, and the motion is
also checked from its positions alone, so that a file whose derivatives do not
match its positions cannot pass: by the mean value theorem the mean velocity
``Δq/Δt`` over an interval equals the velocity somewhere in it, and twice the
second divided difference of three waypoints is a weighted mean of the
acceleration between them; neither can exceed a limit the motion keeps. The
same holds for the mean acceleration ``Δv/Δt`` from stored velocities.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from taskc.check.report import FindingKind
from taskc.timing.limits import limit_vector

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

Issue = tuple[float | None, FindingKind, str]
"""A problem of one motion: its time (s from the motion's start), kind and message."""


@dataclass(frozen=True)
class JointLimits:
    """Limits of some joints, in the order of a motion's columns.

    Attributes:
        names: Joint names.
        lower: Lower position limits.
        upper: Upper position limits.
        velocity: Velocity limits (rad/s, m/s).
        acceleration: Acceleration limits (rad/s², m/s²).
        units: ``"rad"`` or ``"m"`` per joint.
    """

    names: tuple[str, ...]
    lower: FloatArray
    upper: FloatArray
    velocity: FloatArray
    acceleration: FloatArray
    units: tuple[str, ...]

    def __post_init__(self) -> None:
        dof = len(self.names)
        object.__setattr__(self, "velocity", limit_vector(self.velocity, dof, "velocity"))
        object.__setattr__(
            self, "acceleration", limit_vector(self.acceleration, dof, "acceleration")
        )

    def subset(self, indices: IntArray) -> JointLimits:
        """The limits of the joints at ``indices``, in that order."""
        return JointLimits(
            tuple(self.names[i] for i in indices),
            self.lower[indices],
            self.upper[indices],
            self.velocity[indices],
            self.acceleration[indices],
            tuple(self.units[i] for i in indices),
        )


def check_times(times: FloatArray, tolerance: float) -> list[Issue]:
    """Times must start at 0 and increase strictly."""
    issues: list[Issue] = []
    if abs(times[0]) > tolerance:
        issues.append((float(times[0]), "timing", f"the motion starts at t={times[0]:.6g}s, not 0"))
    steps = np.diff(times)
    for i in np.flatnonzero(steps <= 0.0)[:1]:
        issues.append(
            (
                float(times[i + 1]),
                "timing",
                f"times are not strictly increasing: point {i + 1} at t={times[i + 1]:.6g}s "
                f"follows t={times[i]:.6g}s",
            )
        )
    return issues


def check_positions(
    times: FloatArray, positions: FloatArray, limits: JointLimits, tolerance: float
) -> list[Issue]:
    """Every waypoint within the position limits (worst waypoint per joint and side)."""
    issues: list[Issue] = []
    for j, name in enumerate(limits.names):
        unit = limits.units[j]
        column = positions[:, j]
        i = int(np.argmax(column))
        if column[i] > limits.upper[j] + tolerance:
            issues.append(
                (
                    float(times[i]),
                    "position_limit",
                    f"{name} = {column[i]:.4g} {unit} is above its upper limit "
                    f"{limits.upper[j]:.4g} {unit}",
                )
            )
        i = int(np.argmin(column))
        if column[i] < limits.lower[j] - tolerance:
            issues.append(
                (
                    float(times[i]),
                    "position_limit",
                    f"{name} = {column[i]:.4g} {unit} is below its lower limit "
                    f"{limits.lower[j]:.4g} {unit}",
                )
            )
    return issues


def _over(values: FloatArray, limit: FloatArray, margin: float) -> list[tuple[int, int, float]]:
    """``(row, joint, value)`` of the worst sample of each joint over its limit."""
    out: list[tuple[int, int, float]] = []
    if not len(values):
        return out
    magnitude = np.abs(values)
    for j in range(values.shape[1]):
        i = int(np.argmax(magnitude[:, j]))
        if magnitude[i, j] > limit[j] * (1.0 + margin):
            out.append((i, j, float(values[i, j])))
    return out


def _limit_text(kind: str, name: str, value: float, limit: float, unit: str, margin: float) -> str:
    return (
        f"{kind} of {name} {abs(value):.3g} {unit} exceeds limit {limit:.3g} {unit} "
        f"(+{margin:.0%} margin)"
    )


def check_velocities(
    times: FloatArray,
    positions: FloatArray,
    velocities: FloatArray | None,
    limits: JointLimits,
    margin: float,
) -> list[Issue]:
    """Stored velocities, and mean velocities between waypoints, within the limits.

    For each joint only the worst sample is reported (stored values first).
    """
    issues: list[Issue] = []
    reported: set[int] = set()
    if velocities is not None:
        for i, j, value in _over(velocities, limits.velocity, margin):
            unit = f"{limits.units[j]}/s"
            text = _limit_text("velocity", limits.names[j], value, limits.velocity[j], unit, margin)
            issues.append((float(times[i]), "velocity_limit", text))
            reported.add(j)
    mean = np.diff(positions, axis=0) / np.diff(times)[:, None]
    for i, j, value in _over(mean, limits.velocity, margin):
        if j in reported:
            continue
        unit = f"{limits.units[j]}/s"
        text = _limit_text("velocity", limits.names[j], value, limits.velocity[j], unit, margin)
        text += f" (mean from the positions between t={times[i]:.3g}s and t={times[i + 1]:.3g}s)"
        issues.append((float(times[i]), "velocity_limit", text))
    return issues


def check_accelerations(
    times: FloatArray,
    positions: FloatArray,
    velocities: FloatArray | None,
    accelerations: FloatArray | None,
    limits: JointLimits,
    margin: float,
) -> list[Issue]:
    """Stored accelerations, and the accelerations implied by velocities and positions.

    For each joint only the worst sample is reported (stored values first).
    """
    issues: list[Issue] = []
    reported: set[int] = set()
    estimates: list[tuple[FloatArray | None, str]] = [(accelerations, "")]
    dt = np.diff(times)
    if velocities is not None:
        estimates.append((np.diff(velocities, axis=0) / dt[:, None], "velocities"))
    if len(times) > 2:
        slopes = np.diff(positions, axis=0) / dt[:, None]
        span = (times[2:] - times[:-2])[:, None]
        estimates.append((2.0 * np.diff(slopes, axis=0) / span, "positions"))
    for values, source in estimates:
        if values is None:
            continue
        for i, j, value in _over(values, limits.acceleration, margin):
            if j in reported:
                continue
            reported.add(j)
            unit = f"{limits.units[j]}/s²"
            limit = limits.acceleration[j]
            text = _limit_text("acceleration", limits.names[j], value, limit, unit, margin)
            if source:
                text += f" (implied by the {source} from t={times[i]:.3g}s)"
            issues.append((float(times[i]), "acceleration_limit", text))
    return issues


def check_derivatives(
    times: FloatArray,
    positions: FloatArray,
    velocities: FloatArray | None,
    accelerations: FloatArray | None,
    limits: JointLimits,
    margin: float,
    rounding: float,
) -> list[Issue]:
    """Stored velocities and accelerations that do not agree with the positions.

    Velocities: over an interval of length ``Δt`` a motion whose acceleration
    stays within ``A`` has a mean velocity ``Δq/Δt`` within ``A Δt / 4`` of the
    mean ``(v_i + v_{i+1}) / 2`` of its end velocities (the extreme is a
    triangular velocity profile), so a larger difference means the stored
    velocities are not the motion's. ``A`` is the acceleration limit with the
    margin, or the interval's stored or velocity-implied acceleration where
    that is larger (a file over its limits gets a limit finding instead).

    Stored accelerations are not compared: taskc's own are one-sided values at
    the waypoints of a bang-bang profile, which no tolerance short of the limit
    itself separates from wrong ones (they are checked against the limits).

    ``rounding`` (rad/s) is added to the tolerance. For each joint
    only the first interval that disagrees is reported.
    """
    issues: list[Issue] = []
    if len(times) < 2:
        return issues
    dt = np.diff(times)[:, None]
    # The largest acceleration the interval may have: the limit, or more where the
    # file already breaks it (then that is reported as a limit, not as a mismatch).
    limit = np.broadcast_to(limits.acceleration * (1.0 + margin), (len(dt), len(limits.names)))
    if velocities is not None:
        limit = np.maximum(limit, np.abs(np.diff(velocities, axis=0) / dt))
    if accelerations is not None:
        limit = np.maximum(limit, np.maximum(np.abs(accelerations[1:]), np.abs(accelerations[:-1])))
    if velocities is not None:
        mean = np.diff(positions, axis=0) / dt
        ends = 0.5 * (velocities[1:] + velocities[:-1])
        allowed = limit * dt / 4.0 + rounding
        issues += _first_disagreement(
            times,
            np.abs(mean - ends) - allowed,
            limits,
            lambda i, j: (
                f"velocities of {limits.names[j]} do not match its positions between "
                f"t={times[i]:.3g}s and t={times[i + 1]:.3g}s: the positions move at "
                f"{mean[i, j]:.4g} {limits.units[j]}/s on average, the stored velocities "
                f"average {ends[i, j]:.4g} (tolerance {allowed[i, j]:.3g}: acceleration "
                f"limit × Δt / 4)"
            ),
        )
    return issues


def _first_disagreement(
    times: FloatArray,
    excess: FloatArray,
    limits: JointLimits,
    text: Callable[[int, int], str],
) -> list[Issue]:
    """One issue per joint: the first interval where ``excess`` is positive."""
    issues: list[Issue] = []
    for j in range(excess.shape[1]):
        bad = np.flatnonzero(excess[:, j] > 0.0)
        if len(bad):
            i = int(bad[0])
            issues.append((float(times[i]), "derivatives", text(i, j)))
    return issues


def velocity_jumps(
    before: FloatArray,
    after: FloatArray,
    names: tuple[str, ...],
    units: tuple[str, ...],
    tolerance: float,
    what: str,
) -> list[str]:
    """Joints whose velocity jumps from ``before`` to ``after`` by more than ``tolerance``.

    Args:
        before: Velocities just before (full state vector).
        after: Velocities just after.
        names: Joint names of the state vector.
        units: Units per joint.
        tolerance: rad/s (m/s).
        what: Where, e.g. ``"at the start of the motion"``.

    Returns:
        One message per joint.
    """
    out: list[str] = []
    for j in np.flatnonzero(np.abs(after - before) > tolerance):
        out.append(
            f"velocity of {names[j]} jumps from {before[j]:.3g} to {after[j]:.3g} "
            f"{units[j]}/s {what}"
        )
    return out
