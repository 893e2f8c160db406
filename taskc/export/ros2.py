"""``--format ros2``: one ``trajectory_msgs/msg/JointTrajectory`` YAML per motion, and a sequence.

The output directory holds, for every trajectory segment ``i`` of the
solution, ``NNN_STAGE.yaml`` (``NNN`` the segment's index): the message as
``ros2 topic echo`` prints it, so ``ros2 topic pub TOPIC
trajectory_msgs/msg/JointTrajectory "$(cat FILE)"`` sends it. ``sequence.yaml``
lists every segment in execution order: motions and gripper motions (naming
their file) and the scene events between them (attach, detach, allow/forbid
collisions, objects added, removed or moved), each with its time on the
solution's clock.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from taskc.errors import ConfigError, Diagnostic
from taskc.export.timeline import (
    ExportError,
    FloatArray,
    slug,
    solution_steps,
    start_positions,
)
from taskc.record.solution_model import PlannedSolution, SolutionDocument, TrajectorySegment

SEQUENCE_FILE = "sequence.yaml"
SEQUENCE_FORMAT = "taskc.ros2_sequence/1"
NANOSECONDS = 1_000_000_000


def duration_message(seconds: float) -> dict[str, int]:
    """``builtin_interfaces/msg/Duration`` of ``seconds``, rounded to the nanosecond."""
    total = round(seconds * NANOSECONDS)
    return {"sec": total // NANOSECONDS, "nanosec": total % NANOSECONDS}


def duration_seconds(message: dict[str, Any]) -> float:
    """Seconds of a ``builtin_interfaces/msg/Duration`` mapping."""
    return int(message["sec"]) + int(message["nanosec"]) / NANOSECONDS


def _row(values: list[float] | None) -> list[float]:
    return [] if values is None else [float(v) for v in values]


def trajectory_message(segment: TrajectorySegment) -> dict[str, Any]:
    """The segment as a ``JointTrajectory`` mapping (empty lists where a value is unknown).

    Raises:
        ExportError: Two waypoints fall on the same nanosecond.
    """
    points = []
    previous = -1
    for point in segment.points:
        stamp = duration_message(point.t)
        nanoseconds = stamp["sec"] * NANOSECONDS + stamp["nanosec"]
        if nanoseconds <= previous:
            raise ExportError(
                f"segment '{segment.stage}': two waypoints fall on the same nanosecond "
                f"(t={point.t!r} s); time_from_start cannot tell them apart"
            )
        previous = nanoseconds
        points.append(
            {
                "positions": _row(point.positions),
                "velocities": _row(point.velocities),
                "accelerations": _row(point.accelerations),
                "effort": [],
                "time_from_start": stamp,
            }
        )
    return {
        "header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": ""},
        "joint_names": list(segment.joint_names),
        "points": points,
    }


def _dump(path: Path, data: dict[str, Any]) -> None:
    text = yaml.safe_dump(data, sort_keys=False, default_flow_style=None, allow_unicode=True)
    path.write_text(text, encoding="utf-8")


MOTION_EVENTS = ("motion", "gripper")
"""The events of ``sequence.yaml`` that have a trajectory file."""


def end_effector_of(joints: list[str], end_effectors: Mapping[str, frozenset[str]]) -> str | None:
    """The end effector whose group holds every one of ``joints``, or None."""
    for name, group_joints in end_effectors.items():
        if set(joints) <= group_joints:
            return name
    return None


def write_ros2(
    directory: Path,
    document: SolutionDocument,
    solution: PlannedSolution,
    index: int,
    end_effectors: Mapping[str, frozenset[str]] | None = None,
) -> list[Path]:
    """Write the motion files and ``sequence.yaml`` into ``directory``; the files written.

    Args:
        directory: The output folder (it exists).
        document: The solution file.
        solution: The solution to write.
        index: Its index in the file.
        end_effectors: The robot's end effectors and their groups' joints: a motion of
            only such joints is a ``gripper`` event naming its end effector (None: the
            robot is unknown, every motion is a ``motion``).
    """
    steps_out: list[dict[str, Any]] = []
    messages: list[tuple[Path, dict[str, Any]]] = []
    digits = max(3, len(str(len(solution.segments) - 1)))
    for step in solution_steps(solution):
        segment = step.segment
        entry: dict[str, Any] = {"stage": segment.stage, "time": step.start_time}
        if isinstance(segment, TrajectorySegment):
            name = f"{step.index:0{digits}d}_{slug(segment.stage)}.yaml"
            messages.append((directory / name, trajectory_message(segment)))
            eef = end_effector_of(segment.joint_names, end_effectors or {})
            entry = {
                "event": "motion" if eef is None else "gripper",
                **entry,
                "duration": segment.duration,
                "file": name,
                "joint_names": list(segment.joint_names),
            }
            if eef is not None:
                entry["end_effector"] = eef
        else:
            change = segment.scene_change.model_dump(mode="json", exclude_none=True)
            entry = {"event": segment.scene_change.kind, **entry, **change}
        if segment.comment:
            entry["comment"] = segment.comment
        steps_out.append(entry)
    sequence = {
        "format": SEQUENCE_FORMAT,
        "task": document.task,
        "solution": index,
        "cost": solution.cost,
        "duration_s": solution.duration_s,
        "joint_names": list(document.joint_names),
        "start": {"positions": [float(x) for x in start_positions(document, solution)]},
        "steps": steps_out,
    }
    written = []
    for path, message in messages:
        _dump(path, message)
        written.append(path)
    _dump(directory / SEQUENCE_FILE, sequence)
    written.append(directory / SEQUENCE_FILE)
    return written


@dataclass(frozen=True)
class RosTrajectory:
    """A ``JointTrajectory`` YAML read back as arrays (unknown velocities, accelerations: None)."""

    joint_names: tuple[str, ...]
    times: FloatArray
    positions: FloatArray
    velocities: FloatArray | None
    accelerations: FloatArray | None


@dataclass(frozen=True)
class Ros2Export:
    """A ``--format ros2`` directory read back.

    Attributes:
        sequence: ``sequence.yaml`` as parsed.
        motions: The trajectory of every ``motion`` and ``gripper`` step, in order.
    """

    sequence: dict[str, Any]
    motions: list[RosTrajectory]


def _load(path: Path) -> Any:
    try:
        return yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError([Diagnostic(str(path), 0, 0, "", f"cannot read: {exc}")]) from None
    except yaml.YAMLError as exc:
        raise ConfigError([Diagnostic(str(path), 0, 0, "", f"invalid YAML: {exc}")]) from None


def _column(points: list[dict[str, Any]], key: str, dof: int) -> FloatArray | None:
    rows = [point.get(key) or [] for point in points]
    if any(len(row) != dof for row in rows):
        return None
    return np.array(rows, dtype=float).reshape(len(points), dof)


def read_trajectory(path: str | os.PathLike[str]) -> RosTrajectory:
    """Read one ``JointTrajectory`` YAML file.

    Raises:
        ConfigError: The file cannot be read or is not a JointTrajectory mapping.
    """
    file = Path(path)
    data = _load(file)
    try:
        names = tuple(str(n) for n in data["joint_names"])
        points = list(data["points"])
        times = np.array([duration_seconds(p["time_from_start"]) for p in points], dtype=float)
        positions = np.array([p["positions"] for p in points], dtype=float)
    except (KeyError, TypeError, ValueError) as exc:
        message = f"not a JointTrajectory (joint_names, points): {exc}"
        raise ConfigError([Diagnostic(str(file), 0, 0, "", message)]) from None
    dof = len(names)
    return RosTrajectory(
        names,
        times,
        positions.reshape(len(points), dof),
        _column(points, "velocities", dof),
        _column(points, "accelerations", dof),
    )


def read_ros2(directory: str | os.PathLike[str]) -> Ros2Export:
    """Read a directory written by ``taskc export --format ros2``.

    Raises:
        ConfigError: ``sequence.yaml`` or a motion file is missing or malformed.
    """
    folder = Path(directory)
    sequence = _load(folder / SEQUENCE_FILE)
    if not isinstance(sequence, dict) or sequence.get("format") != SEQUENCE_FORMAT:
        message = f"not a taskc ROS 2 export: expected format '{SEQUENCE_FORMAT}'"
        raise ConfigError([Diagnostic(str(folder / SEQUENCE_FILE), 0, 0, "format", message)])
    motions = [
        read_trajectory(folder / str(step["file"]))
        for step in sequence.get("steps", [])
        if isinstance(step, dict) and step.get("event") in MOTION_EVENTS
    ]
    return Ros2Export(sequence, motions)
