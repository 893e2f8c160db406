"""``--format npz``: the solution's arrays in one NumPy ``.npz`` archive (no pickled objects).

Keys (``N`` waypoints of the whole solution, ``M`` of one segment, ``D`` joints of the file):

- ``joint_names`` ``(D,)`` str; ``t`` ``(N,)``, ``positions`` and ``velocities``
  ``(N, D)``: the whole solution as full states at every waypoint, on the
  solution's clock (strictly increasing; at a join of two motions the end of
  the earlier one is kept).
- ``motion_segments`` ``(K,)`` int: the indexes of the solution's trajectory
  segments; ``stages`` ``(K,)`` str: their stage paths.
- For each such segment ``i``: ``segment_i/joint_names`` ``(d,)``,
  ``segment_i/start_time`` ``()``, ``segment_i/t`` ``(M,)`` (seconds from the
  segment's start), ``segment_i/positions`` ``(M, d)``, and
  ``segment_i/velocities`` / ``segment_i/accelerations`` when the file has them.
"""

from __future__ import annotations

import os
import zipfile
from pathlib import Path

import numpy as np

from taskc.errors import ConfigError, Diagnostic
from taskc.export.timeline import FloatArray, Timeline, solution_steps
from taskc.record.solution_model import PlannedSolution, TrajectorySegment


def whole_solution(timeline: Timeline) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The timeline's waypoints with repeated times dropped (the first of equal times kept)."""
    keep = np.concatenate([[True], np.diff(timeline.times) > 0.0])
    return timeline.times[keep], timeline.positions[keep], timeline.velocities[keep]


def npz_arrays(timeline: Timeline, solution: PlannedSolution) -> dict[str, np.ndarray]:
    """Every array of the archive, by key."""
    t, q, v = whole_solution(timeline)
    arrays: dict[str, np.ndarray] = {
        "joint_names": np.array(timeline.joint_names, dtype=str),
        "t": t,
        "positions": q,
        "velocities": v,
    }
    indexes: list[int] = []
    stages: list[str] = []
    for step in solution_steps(solution):
        segment = step.segment
        if not isinstance(segment, TrajectorySegment):
            continue
        indexes.append(step.index)
        stages.append(segment.stage)
        key = f"segment_{step.index}"
        arrays[f"{key}/joint_names"] = np.array(segment.joint_names, dtype=str)
        arrays[f"{key}/start_time"] = np.array(step.start_time)
        arrays[f"{key}/t"] = segment.times()
        arrays[f"{key}/positions"] = segment.positions()
        for name, values in (
            ("velocities", segment.velocities()),
            ("accelerations", segment.accelerations()),
        ):
            if values is not None:
                arrays[f"{key}/{name}"] = values
    arrays["motion_segments"] = np.array(indexes, dtype=np.int64)
    arrays["stages"] = np.array(stages, dtype=str)
    return arrays


def write_npz(path: Path, timeline: Timeline, solution: PlannedSolution) -> None:
    """Write the archive to ``path`` (compressed)."""
    with path.open("wb") as stream:
        np.savez_compressed(stream, **npz_arrays(timeline, solution))  # type: ignore[arg-type]


def read_npz(path: str | os.PathLike[str]) -> dict[str, np.ndarray]:
    """Read an archive written by ``taskc export --format npz``: its arrays by key.

    Raises:
        ConfigError: The file cannot be read or is not such an archive.
    """
    file = os.fspath(path)
    try:
        with np.load(file, allow_pickle=False) as archive:
            arrays = {key: archive[key] for key in archive.files}
    except (OSError, ValueError, zipfile.BadZipFile) as exc:
        raise ConfigError([Diagnostic(file, 0, 0, "", f"cannot read the archive: {exc}")]) from None
    if "joint_names" not in arrays or "t" not in arrays:
        message = "not a taskc export: the keys joint_names and t are missing"
        raise ConfigError([Diagnostic(file, 0, 0, "", message)])
    return arrays
