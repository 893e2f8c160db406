"""One solution of a solution file as a sequence of steps on one clock, and its resampling.

A solution's segments run one after another: a trajectory segment takes its
duration, a scene change takes no time. :func:`solution_steps` gives each its
start time on the solution's clock; :class:`Timeline` is the whole solution as
full robot states (every joint of the file) at the waypoints, evaluated between
waypoints by cubic Hermite interpolation (docs/export.md states the error bound).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from taskc.errors import TaskcError
from taskc.record.solution_model import (
    PlannedSolution,
    SceneChangeSegment,
    SolutionDocument,
    TrajectorySegment,
)

FloatArray = NDArray[np.float64]


class ExportError(TaskcError):
    """A solution cannot be exported as asked (no such solution, a bad rate, an output path)."""


def select_solution(document: SolutionDocument, index: int) -> PlannedSolution:
    """Solution ``index`` (0 = the best) of ``document``.

    Raises:
        ExportError: There is no such solution.
    """
    count = len(document.solutions)
    if count == 0:
        raise ExportError("the file holds no solution to export (planning found none)")
    if not 0 <= index < count:
        have = (
            "1 solution (--solution 0)" if count == 1 else f"{count} solutions (0 to {count - 1})"
        )
        raise ExportError(f"there is no solution {index}: the file has {have}")
    return document.solutions[index]


def start_positions(document: SolutionDocument, solution: PlannedSolution) -> FloatArray:
    """The full state ``solution`` starts from: its own start, else the file's."""
    start = solution.start if solution.start is not None else document.start
    return np.array(start.positions, dtype=float)


@dataclass(frozen=True)
class Step:
    """One segment of a solution, placed on the solution's clock.

    Attributes:
        index: The segment's index in the solution.
        start_time: Seconds from the solution's start at which it begins.
        segment: The trajectory or scene-change segment.
    """

    index: int
    start_time: float
    segment: TrajectorySegment | SceneChangeSegment

    @property
    def end_time(self) -> float:
        """Seconds from the solution's start at which it ends."""
        if isinstance(self.segment, TrajectorySegment):
            return self.start_time + self.segment.duration
        return self.start_time


def solution_steps(solution: PlannedSolution) -> list[Step]:
    """The solution's segments in execution order, each with its start time."""
    steps: list[Step] = []
    clock = 0.0
    for index, segment in enumerate(solution.segments):
        step = Step(index, clock, segment)
        steps.append(step)
        clock = step.end_time
    return steps


def slug(text: str) -> str:
    """A stage path as a file-name part: letters, digits, ``-`` and ``_`` only."""
    return re.sub(r"[^A-Za-z0-9_-]+", "_", text).strip("_") or "stage"


@dataclass(frozen=True)
class Timeline:
    """A whole solution as full robot states on one clock.

    Attributes:
        joint_names: The file's joints, the columns of ``positions``.
        times: Waypoint times from the solution's start, non-decreasing (a join
            of two segments appears twice: the end of one, the start of the next).
        positions: Full states at ``times``, shape ``(N, len(joint_names))``.
        velocities: Full joint velocities at ``times`` (0 for joints a segment does not move).
    """

    joint_names: tuple[str, ...]
    times: FloatArray
    positions: FloatArray
    velocities: FloatArray

    @property
    def duration(self) -> float:
        """Seconds: the time of the last waypoint."""
        return float(self.times[-1])

    def sample(self, times: FloatArray) -> FloatArray:
        """Positions at ``times`` (clipped to the motion) by cubic Hermite interpolation.

        Between two waypoints, each joint follows the cubic that has the
        waypoints' positions and velocities at both ends; at a waypoint time the
        result is the waypoint's position exactly.
        """
        t = np.clip(np.asarray(times, dtype=float), 0.0, self.duration)
        # The interval [times[k], times[k + 1]] of positive length that holds t (the first one
        # whose end is at or after t, so a join's time maps to the segment that ends there).
        lengths = np.diff(self.times)
        usable = np.flatnonzero(lengths > 0.0)
        if usable.size == 0:
            return np.repeat(self.positions[-1:], len(t), axis=0)
        ends = self.times[usable + 1]
        k = usable[np.minimum(np.searchsorted(ends, t, side="left"), usable.size - 1)]
        h = lengths[k][:, None]
        s = ((t - self.times[k])[:, None]) / h
        q0, q1 = self.positions[k], self.positions[k + 1]
        m0, m1 = self.velocities[k] * h, self.velocities[k + 1] * h
        s2, s3 = s * s, s * s * s
        result = (
            (2 * s3 - 3 * s2 + 1) * q0
            + (s3 - 2 * s2 + s) * m0
            + (-2 * s3 + 3 * s2) * q1
            + (s3 - s2) * m1
        )
        exact_start = s[:, 0] == 0.0
        exact_end = s[:, 0] == 1.0
        result[exact_start] = q0[exact_start]
        result[exact_end] = q1[exact_end]
        return np.asarray(result, dtype=float)

    def hermite_acceleration_bound(self) -> FloatArray:
        """Per joint, the largest |second derivative| of the interpolating cubics.

        A cubic's second derivative is linear, so its largest value on an
        interval is at one of the interval's ends:
        ``q''(0) = (6 Δq − (4 v0 + 2 v1) h) / h²`` and
        ``q''(h) = (−6 Δq + (2 v0 + 4 v1) h) / h²``.
        """
        lengths = np.diff(self.times)
        keep = lengths > 0.0
        h = lengths[keep][:, None]
        dq = np.diff(self.positions, axis=0)[keep]
        v0, v1 = self.velocities[:-1][keep], self.velocities[1:][keep]
        if h.size == 0:
            return np.zeros(len(self.joint_names))
        start = np.abs(6 * dq - (4 * v0 + 2 * v1) * h) / h**2
        end = np.abs(-6 * dq + (2 * v0 + 4 * v1) * h) / h**2
        return np.asarray(np.maximum(start, end).max(axis=0), dtype=float)


def solution_timeline(document: SolutionDocument, solution: PlannedSolution) -> Timeline:
    """The whole solution as full states at every waypoint of its trajectory segments."""
    names = tuple(document.joint_names)
    column = {name: i for i, name in enumerate(names)}
    state = start_positions(document, solution)
    times: list[float] = [0.0]
    positions: list[FloatArray] = [state.copy()]
    velocities: list[FloatArray] = [np.zeros(len(names))]
    for step in solution_steps(solution):
        segment = step.segment
        if not isinstance(segment, TrajectorySegment):
            continue
        columns = [column[name] for name in segment.joint_names]
        seg_q = segment.positions()
        seg_v = segment.velocities()
        for i, t in enumerate(segment.times()):
            state = state.copy()
            state[columns] = seg_q[i]
            speed = np.zeros(len(names))
            if seg_v is not None:
                speed[columns] = seg_v[i]
            times.append(step.start_time + float(t))
            positions.append(state)
            velocities.append(speed)
    return Timeline(names, np.array(times), np.array(positions), np.array(velocities))
