"""The stage tree as text with MTC's rviz columns: name, ✓ solutions, ✗ failures, time."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any, Protocol

__all__ = ["StageCounts", "StageRow", "format_stage_tree", "stage_depth", "stage_name"]


class StageRow(Protocol):
    """What the tree needs of a stage (``taskc.core.StageStatistics`` has it)."""

    @property
    def path(self) -> str:
        """Path below the task root, ``""`` for the root."""
        ...

    @property
    def num_solutions(self) -> int:
        """Successful solutions."""
        ...

    @property
    def num_failures(self) -> int:
        """Failed attempts."""
        ...

    @property
    def time_s(self) -> float:
        """Seconds spent computing."""
        ...


@dataclass(frozen=True)
class StageCounts:
    """A stage's counts as read back from a recording or a solution file.

    Attributes:
        path: Path below the task root (``""`` for the root).
        num_solutions: Successful solutions.
        num_failures: Failed attempts.
        time_s: Seconds spent computing.
        kind: The stage's role, e.g. ``"generator"`` (``""`` if unknown).
        properties: The user properties set on the stage (``properties:``), by name.
    """

    path: str
    num_solutions: int
    num_failures: int
    time_s: float
    kind: str = ""
    properties: dict[str, Any] = field(default_factory=dict)


def stage_depth(path: str) -> int:
    """Depth of a stage from its path below the root (the root is 0)."""
    return path.count("/") + 1 if path else 0


def stage_name(path: str, root_name: str = "task") -> str:
    """The last part of ``path`` (``root_name`` for the root)."""
    return path.rsplit("/", 1)[-1] if path else root_name


def _label(row: StageRow, root_name: str) -> str:
    depth = getattr(row, "depth", None)
    name = getattr(row, "name", None)
    if not isinstance(depth, int):
        depth = stage_depth(row.path)
    if not isinstance(name, str) or not name:
        name = stage_name(row.path, root_name)
    return "  " * depth + name


def format_stage_tree(
    statistics: Iterable[StageRow], *, root_name: str = "task", mark_failing: bool = True
) -> str:
    """The tree of stages, indented by depth, with ✓, ✗ and time columns.

    Stages are shown in the order given (depth first, root first, as
    ``Task.statistics()`` returns them). With ``mark_failing`` a stage that
    failed without any solution is flagged with ``◀``: where to look first.

    Example::

        stage                  ✓     ✗      time
        pick and place         2     0   1.234 s
          current state        1     0   0.000 s
          grasp pose IK        8    16   0.201 s

    Args:
        statistics: The stages.
        root_name: The name shown for the root (path ``""``).
        mark_failing: Flag stages with failures and no solution.
    """
    rows = list(statistics)
    labels = [_label(r, root_name) for r in rows]
    width = max([len("stage"), *(len(label) for label in labels)])
    lines = [f"{'stage':<{width}}  {'✓':>5} {'✗':>5} {'time':>9}"]
    for row, label in zip(rows, labels, strict=True):
        flag = "  ◀" if mark_failing and row.num_solutions == 0 and row.num_failures else ""
        lines.append(
            f"{label:<{width}}  {row.num_solutions:>5} {row.num_failures:>5}"
            f" {row.time_s:>7.3f} s{flag}"
        )
    return "\n".join(lines)
