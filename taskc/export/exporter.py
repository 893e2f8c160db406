"""``export_solution``: read a solution file and write one solution in a chosen format."""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from enum import StrEnum
from pathlib import Path

from taskc.errors import ConfigError, TaskcError
from taskc.export.csv_table import DEFAULT_RATE_HZ, interpolation_error_bound, write_csv
from taskc.export.npz_arrays import write_npz
from taskc.export.ros2 import write_ros2
from taskc.export.timeline import ExportError, select_solution, solution_timeline
from taskc.record.solution_file import SolutionDocument, read_solution_file


class ExportFormat(StrEnum):
    """The formats of ``taskc export``."""

    ROS2 = "ros2"
    CSV = "csv"
    NPZ = "npz"


@dataclass(frozen=True)
class ExportResult:
    """What an export wrote.

    Attributes:
        paths: The files written.
        notes: Lines for the user (sample count, interpolation error bound).
    """

    paths: list[Path]
    notes: list[str] = field(default_factory=list)


def _end_effectors(
    document: SolutionDocument, base_dir: Path
) -> tuple[dict[str, frozenset[str]] | None, list[str]]:
    """The robot's end effectors with their groups' joints, found as ``taskc check`` finds it."""
    from taskc.check.robot_source import load_document_robot

    try:
        robot, _ = load_document_robot(document, base_dir)
    except TaskcError as error:
        reason = str(error).splitlines()[0]
        if isinstance(error, ConfigError) and error.diagnostics:
            first = error.diagnostics[0]
            reason = f"{first.path}: {first.message}" if first.path else first.message
        return None, [f"note: gripper motions are not marked (robot not loaded: {reason})"]
    found = {
        name: frozenset(robot.group(eef.group).joint_names)
        for name, eef in robot.end_effectors.items()
    }
    return found, []


def _prepare_output(out: Path, fmt: ExportFormat) -> None:
    """Refuse an output path that cannot be written; create the ros2 directory."""
    parent = out.parent if str(out.parent) else Path(".")
    if not parent.is_dir():
        raise ExportError(f"{out}: the folder {parent} does not exist")
    if fmt is ExportFormat.ROS2:
        if out.exists() and not out.is_dir():
            raise ExportError(f"{out}: is a file; --format ros2 writes a folder (give a new name)")
        out.mkdir(exist_ok=True)
    elif out.is_dir():
        raise ExportError(f"{out}: is a folder; --format {fmt.value} writes a file")


def export_solution(
    source: str | os.PathLike[str],
    fmt: ExportFormat,
    out: str | os.PathLike[str],
    *,
    solution: int = 0,
    rate: float | None = None,
) -> ExportResult:
    """Export solution ``solution`` of the solution file ``source`` to ``out``.

    Args:
        source: A ``taskc.solution/2`` file.
        fmt: The output format.
        out: A folder for ``ros2``, a file for ``csv`` and ``npz``.
        solution: Which solution (0 = the best).
        rate: Samples per second of ``csv`` (default :data:`DEFAULT_RATE_HZ`).

    Raises:
        ConfigError: ``source`` cannot be read or is not a valid solution file.
        ExportError: No such solution, a bad rate, or an output path that cannot be written.
    """
    if rate is not None and fmt is not ExportFormat.CSV:
        raise ExportError(f"--rate applies to --format csv only (not {fmt.value})")
    document = read_solution_file(source)
    chosen = select_solution(document, solution)
    target = Path(out)
    _prepare_output(target, fmt)
    timeline = solution_timeline(document, chosen)
    try:
        if fmt is ExportFormat.ROS2:
            end_effectors, notes = _end_effectors(document, Path(source).parent)
            paths = write_ros2(target, document, chosen, solution, end_effectors)
            return ExportResult(paths, notes)
        if fmt is ExportFormat.NPZ:
            write_npz(target, timeline, chosen)
            return ExportResult([target])
        hz = DEFAULT_RATE_HZ if rate is None else rate
        count = write_csv(target, timeline, hz)
        bound = float(interpolation_error_bound(timeline, hz).max(initial=0.0))
        notes = [
            f"{count} samples at {hz:g} Hz over {timeline.duration:.3f} s; linear interpolation "
            f"between rows is within {bound:.2g} rad (m) of the motion"
        ]
        return ExportResult([target], notes)
    except OSError as exc:
        raise ExportError(f"{target}: cannot write: {exc.strerror or exc}") from None
