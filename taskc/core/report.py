"""Per-stage statistics and the text reports ``print_state`` and ``explain_failure``."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import asdict, dataclass
from typing import Any

from taskc.core.stage import Stage

__all__ = ["StageStatistics", "explain_failure", "format_state", "stage_statistics"]


@dataclass(frozen=True)
class StageStatistics:
    """What one stage did during planning.

    Attributes:
        path: Path below the task root (``""`` for the root).
        full_path: Path including the root's name.
        name: The stage's name.
        kind: Its role, e.g. ``"generator"``, ``"serial"``.
        flow: Flow symbols of its resolved interface, e.g. ``"→ →"``.
        depth: Number of ancestors.
        num_solutions: Successful solutions.
        num_failures: Failures, including silent ones.
        time_s: Seconds spent computing (children included for containers).
        num_computes: Number of compute calls.
    """

    path: str
    full_path: str
    name: str
    kind: str
    flow: str
    depth: int
    num_solutions: int
    num_failures: int
    time_s: float
    num_computes: int

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict."""
        return asdict(self)


def stage_statistics(stage: Stage) -> StageStatistics:
    """Statistics of one stage."""
    return StageStatistics(
        path=stage.relative_path,
        full_path=stage.path,
        name=stage.name,
        kind=stage.kind,
        flow=stage.flow,
        depth=stage.depth,
        num_solutions=stage.num_solutions,
        num_failures=stage.num_failures,
        time_s=stage.compute_time,
        num_computes=stage.num_computes,
    )


def format_state(stages: Iterable[Stage]) -> str:
    """One line per stage, indented by depth: flow, solutions, failures, time.

    Example::

        task             ← →   2 solutions   0 failures  0.012 s
          current state  ← →   1 solution    0 failures  0.000 s
    """
    rows = [(stage, "  " * stage.depth + stage.name) for stage in stages]
    width = max((len(label) for _, label in rows), default=0)
    lines = []
    for stage, label in rows:
        sol = stage.num_solutions
        fail = stage.num_failures
        lines.append(
            f"{label:<{width}}  {stage.flow}  {sol:>4} solution{'s' if sol != 1 else ' '}"
            f"  {fail:>4} failure{'s' if fail != 1 else ' '}  {stage.compute_time:.3f} s"
        )
    return "\n".join(lines)


def explain_failure(stages: Iterable[Stage], max_comments: int = 3) -> str:
    """Name the first stage that failed without any solution, with its failure comments.

    Returns:
        ``"Failing stage:"`` and, on the next line,
        ``"<path> (0/<failures>): <comment>[; <comment>...]"``; or ``""`` if no stage
        failed that way.
    """
    for stage in stages:
        if stage.num_solutions == 0 and stage.num_failures > 0:
            comments: list[str] = []
            for failure in stage.failures:
                if failure.comment and failure.comment not in comments:
                    comments.append(failure.comment)
                if len(comments) >= max_comments:
                    break
            text = "; ".join(comments) if comments else "(no comment)"
            return f"Failing stage:\n{stage.path} (0/{stage.num_failures}): {text}"
    return ""
