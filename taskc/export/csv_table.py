"""``--format csv``: the whole solution resampled at a fixed rate, one row per sample.

The first row is the header ``time,JOINT,...`` (every joint of the solution
file, in its order); each further row is a time in seconds from the
solution's start and the joint positions then. Rows are ``k / rate`` for
``k = 0, 1, ...`` and a last row at the solution's end time, so the first and
last rows are the start and end states exactly.
"""

from __future__ import annotations

import csv
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from taskc.errors import ConfigError, Diagnostic
from taskc.export.timeline import ExportError, FloatArray, Timeline

DEFAULT_RATE_HZ = 100.0
"""Samples per second when ``--rate`` is not given."""

END_MERGE_S = 1e-9
"""A grid sample this close before the end time is replaced by the end sample."""


def sample_times(duration: float, rate: float) -> FloatArray:
    """``k / rate`` for every ``k`` up to ``duration``, and ``duration`` last; strictly increasing.

    Raises:
        ExportError: ``rate`` is not a positive finite number.
    """
    if not (math.isfinite(rate) and rate > 0.0):
        raise ExportError(f"--rate must be a positive number of samples per second, got {rate}")
    count = math.floor(duration * rate + 1e-12) + 1
    grid = np.arange(count, dtype=float) / rate
    grid = grid[grid < duration - END_MERGE_S]
    return np.append(grid, duration)


def interpolation_error_bound(timeline: Timeline, rate: float) -> FloatArray:
    """Per joint, how far linear interpolation between rows can be from the exported motion.

    The rows sample the Hermite cubics of :meth:`Timeline.sample`; between two
    rows ``h = 1 / rate`` apart, a function whose second derivative stays
    within ``A`` is within ``A h² / 8`` of the straight line between its
    samples. ``A`` is :meth:`Timeline.hermite_acceleration_bound`.
    """
    return timeline.hermite_acceleration_bound() / (8.0 * rate * rate)


def write_csv(path: Path, timeline: Timeline, rate: float) -> int:
    """Write the resampled solution to ``path``; the number of samples written."""
    times = sample_times(timeline.duration, rate)
    positions = timeline.sample(times)
    with path.open("w", encoding="utf-8", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(["time", *timeline.joint_names])
        for t, row in zip(times, positions, strict=True):
            writer.writerow([repr(float(t)), *(repr(float(x)) for x in row)])
    return len(times)


@dataclass(frozen=True)
class CsvTable:
    """An exported CSV read back.

    Attributes:
        joint_names: The joint columns, in order.
        times: Sample times in seconds, shape ``(N,)``.
        positions: Joint positions, shape ``(N, len(joint_names))``.
    """

    joint_names: tuple[str, ...]
    times: FloatArray
    positions: FloatArray

    def at(self, times: FloatArray) -> FloatArray:
        """Positions at ``times`` by linear interpolation between rows."""
        t = np.asarray(times, dtype=float)
        columns = [
            np.interp(t, self.times, self.positions[:, j]) for j in range(self.positions.shape[1])
        ]
        return np.stack(columns, axis=-1)


def read_csv(path: str | os.PathLike[str]) -> CsvTable:
    """Read a CSV written by ``taskc export --format csv``.

    Raises:
        ConfigError: The file cannot be read or is not such a table (naming the line).
    """
    file = os.fspath(path)

    def fail(line: int, message: str) -> ConfigError:
        return ConfigError([Diagnostic(file, line, 0, "", message)])

    try:
        with open(file, encoding="utf-8", newline="") as stream:
            rows = list(csv.reader(stream))
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise fail(0, f"cannot read the file: {exc}") from None
    if not rows or not rows[0] or rows[0][0] != "time":
        raise fail(1, "expected a header row 'time,JOINT,...'")
    names = tuple(rows[0][1:])
    values: list[list[float]] = []
    for number, row in enumerate(rows[1:], start=2):
        if len(row) != len(names) + 1:
            raise fail(number, f"{len(row)} values for {len(names) + 1} columns")
        try:
            values.append([float(x) for x in row])
        except ValueError:
            raise fail(number, "a value is not a number") from None
    if not values:
        raise fail(2, "no samples")
    table = np.array(values, dtype=float)
    return CsvTable(names, table[:, 0].copy(), table[:, 1:].copy())
