"""Read a plan recording back with rerun's own reader: for tests and ``taskc inspect``.

rerun is imported inside the functions, so importing this module stays light.
"""

from __future__ import annotations

import json
import os
import warnings
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from taskc.errors import ConfigError, Diagnostic
from taskc.record.stage_tree import StageCounts

__all__ = [
    "Attempt",
    "RecordingSummary",
    "SolutionTimeline",
    "check_recording",
    "read_recording",
]

_ROBOT_PREFIX = "/robot/"
_VISUALS = "/visual_geometries/"
_MESH_COLUMNS = ("Asset3D:blob", "Mesh3D:vertex_positions")


@dataclass(frozen=True)
class Attempt:
    """One entry of a stage on the ``attempt`` timeline.

    Attributes:
        index: Its sequence number on the ``attempt`` timeline.
        stage: The stage's path below the root.
        label: ``"solution i/n"`` or ``"failure i/n"``.
        failed: Whether it is a failure.
        cost: Its cost (None for a failure: infinite).
        comment: Its comment (a failure's reason).
        markers: ``(kind, name)`` of its markers.
        text: The line shown in the viewer's log.
    """

    index: int
    stage: str
    label: str
    failed: bool
    cost: float | None
    comment: str
    markers: tuple[tuple[str, str], ...]
    text: str


@dataclass(frozen=True)
class SolutionTimeline:
    """One played solution.

    Attributes:
        timeline: ``solution_<k>``.
        cost: The solution's cost.
        frames: Number of frames (trajectory points) on the timeline.
    """

    timeline: str
    cost: float | None
    frames: int


@dataclass
class RecordingSummary:
    """What a plan recording holds, as read back from the file.

    Attributes:
        path: The file.
        application_id: The recording's application id (``taskc`` for ours).
        task: The task's name (``""`` if the file is not a taskc plan recording).
        entity_paths: Every entity path with data.
        robot_meshes: Entities of the robot's visual geometry that carry a mesh,
            ``/robot/<urdf name>/visual_geometries/<link>/visual_<i>``.
        timelines: Each timeline and its number of distinct frames.
        stages: Per-stage counts, in tree order (depth first, root first).
        attempts: Per stage path, its attempts in ``attempt`` order.
        solutions: The played solutions, best first.
        texts: Every text logged (log lines and documents).
        tree: The stage-tree document.
        blueprint: Whether the file holds a blueprint.
        complete: Whether taskc's end marker and rerun's footer, both written last, are
            there (False: the file is truncated).
    """

    path: Path
    application_id: str = ""
    task: str = ""
    entity_paths: set[str] = field(default_factory=set)
    robot_meshes: list[str] = field(default_factory=list)
    timelines: dict[str, int] = field(default_factory=dict)
    stages: list[StageCounts] = field(default_factory=list)
    attempts: dict[str, list[Attempt]] = field(default_factory=dict)
    solutions: list[SolutionTimeline] = field(default_factory=list)
    texts: list[str] = field(default_factory=list)
    tree: str = ""
    blueprint: bool = False
    complete: bool = False

    def mesh_links(self) -> set[str]:
        """The robot links whose visual meshes are in the recording."""
        return {e.split(_VISUALS, 1)[1].split("/", 1)[0] for e in self.robot_meshes}

    def stage(self, path: str) -> StageCounts | None:
        """The counts of the stage at ``path`` (below the root), or None."""
        return next((s for s in self.stages if s.path == path), None)


def _error(file: str, message: str) -> ConfigError:
    return ConfigError([Diagnostic(file, 0, 0, "", message)])


def _open(path: str | os.PathLike[str]) -> Any:
    return _open_with_footer(path)[0]


def _open_with_footer(path: str | os.PathLike[str]) -> tuple[Any, bool]:
    """The reader, and whether the file ends with rerun's footer (written when it is closed)."""
    file = os.fspath(path)
    if not os.path.exists(file):
        raise _error(file, "file not found")
    if os.path.isdir(file):
        raise _error(file, "is a directory, not a recording")
    if not os.path.isfile(file):
        raise _error(file, "is not a regular file (a device or a pipe), not a recording")
    from rerun.chunk import RrdReader

    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            reader = RrdReader(file)
        footer = not any("no footer" in str(w.message) for w in caught)
        recordings = reader.recordings()
    except (RuntimeError, ValueError, OSError) as exc:
        raise _error(file, f"not a rerun recording (.rrd): {exc}") from None
    if not recordings:
        raise _error(file, "holds no recording (a blueprint-only or empty .rrd)")
    return reader, footer


def check_recording(path: str | os.PathLike[str]) -> None:
    """Check that ``path`` is a readable rerun recording, without reading its data.

    Raises:
        ConfigError: The file is missing, a directory, not an ``.rrd`` or holds
            no recording.
    """
    _open(path)


def _strings(values: list[Any] | None) -> list[str]:
    if not values:
        return []
    return [str(v) for v in values if v is not None]


def read_recording(path: str | os.PathLike[str]) -> RecordingSummary:
    """Read a recording back: entities, timelines, stages, attempts, solutions, texts.

    Raises:
        ConfigError: The file is missing, unreadable or not a rerun recording.
    """
    reader, footer = _open_with_footer(path)
    file = os.fspath(path)
    summary = RecordingSummary(Path(file))
    summary.application_id = reader.recordings()[0].application_id
    summary.blueprint = bool(reader.blueprints())
    frames: dict[str, set[int]] = defaultdict(set)
    stage_rows: list[tuple[int, StageCounts]] = []
    attempts: list[Attempt] = []
    solution_info: dict[str, dict[str, Any]] = {}
    try:
        chunks = reader.stream().to_chunks()
    except (RuntimeError, ValueError) as exc:
        raise _error(file, f"cannot read the recording: {exc}") from None
    try:
        _read_chunks(chunks, summary, frames, stage_rows, attempts, solution_info)
        summary.complete = summary.complete and footer
        summary.timelines = {name: len(values) for name, values in sorted(frames.items())}
        summary.stages = [counts for _, counts in sorted(stage_rows, key=lambda r: r[0])]
        for attempt in sorted(attempts, key=lambda a: a.index):
            summary.attempts.setdefault(attempt.stage, []).append(attempt)
        ordered = sorted(solution_info.values(), key=lambda s: int(s["timeline"].split("_")[-1]))
        summary.solutions = [
            SolutionTimeline(s["timeline"], s.get("cost"), int(s["frames"])) for s in ordered
        ]
    except (KeyError, TypeError, ValueError, AttributeError, IndexError) as exc:
        # Another application's data under taskc's names, or a damaged file.
        what = f"{type(exc).__name__}: {exc}"[:200]
        raise _error(file, f"not a taskc plan recording (unexpected content: {what})") from None
    except (RuntimeError, OSError) as exc:
        raise _error(file, f"cannot read the recording: {exc}") from None
    return summary


def _columns(batch: Any) -> dict[str, list[Any]]:
    """A record batch as lists, times and durations as integers (nanoseconds).

    ``to_pydict`` would turn nanosecond timestamps into ``datetime`` objects and
    fail on values those cannot hold (another application's time timeline).
    """
    import pyarrow as pa  # type: ignore[import-untyped]

    out: dict[str, list[Any]] = {}
    for name, column in zip(batch.schema.names, batch.columns, strict=True):
        if pa.types.is_temporal(column.type):
            column = column.cast(pa.int64())
        out[name] = column.to_pylist()
    return out


def _read_chunks(
    chunks: Any,
    summary: RecordingSummary,
    frames: dict[str, set[int]],
    stage_rows: list[tuple[int, StageCounts]],
    attempts: list[Attempt],
    solution_info: dict[str, dict[str, Any]],
) -> None:
    """Collect what the chunks hold into ``summary`` and the other accumulators."""
    for chunk in chunks:
        entity = chunk.entity_path
        data = _columns(chunk.to_record_batch())
        if chunk.num_rows:
            summary.entity_paths.add(entity)
        for timeline in chunk.timeline_names:
            frames[timeline].update(int(v) for v in data.get(timeline, []) if v is not None)
        if (
            entity.startswith(_ROBOT_PREFIX)
            and _VISUALS in entity
            and any(any(data.get(c) or []) for c in _MESH_COLUMNS)
        ):
            summary.robot_meshes.append(entity)
        for cell in data.get("TextLog:text", []):
            summary.texts.extend(_strings(cell))
        for cell in data.get("TextDocument:text", []):
            summary.texts.extend(_strings(cell))
            if entity == "/task/tree":
                summary.tree = "\n".join(_strings(cell))
        for cell in data.get("task", []):
            for text in _strings(cell):
                summary.task = str(json.loads(text).get("name", ""))
        for cell in data.get("stage", []):
            for text in _strings(cell):
                row = json.loads(text)
                counts = StageCounts(
                    path=row["path"],
                    num_solutions=int(row["solutions"]),
                    num_failures=int(row["failures"]),
                    time_s=float(row["time_s"]),
                    kind=str(row.get("kind", "")),
                    properties=dict(row.get("properties", {})),
                )
                stage_rows.append((int(row.get("order", len(stage_rows))), counts))
        if any(cell for cell in data.get("recording_end", [])):
            summary.complete = True  # with the footer too: checked by read_recording
        for cell in data.get("summary", []):
            for text in _strings(cell):
                info = json.loads(text)
                solution_info[info["timeline"]] = info
        texts = data.get("TextLog:text", [])
        indices = data.get("attempt", [])
        for i, cell in enumerate(data.get("attempt_record", [])):
            for text in _strings(cell):
                record = json.loads(text)
                line = _strings(texts[i])[0] if i < len(texts) and texts[i] else ""
                attempts.append(
                    Attempt(
                        index=int(indices[i]) if i < len(indices) else -1,
                        stage=record["stage"],
                        label=record["label"],
                        failed=bool(record["failed"]),
                        cost=record.get("cost"),
                        comment=record.get("comment", ""),
                        markers=tuple((m["kind"], m["name"]) for m in record.get("markers", [])),
                        text=line,
                    )
                )
