"""The text of ``taskc inspect``: the stage tree, or one stage's attempts, from a file.

Reads a recording (``.rrd``, every attempt with its comment) or a solution file
(``solution.json``: counts and the segments of the full solutions only).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from taskc.errors import ConfigError, Diagnostic, closest, unknown_name
from taskc.record.stage_tree import StageCounts, format_stage_tree, stage_name

__all__ = ["find_stage", "inspect_file"]


def _is_solution_file(path: Path) -> bool:
    if path.suffix.lower() == ".json":
        return True
    try:
        with path.open("rb") as stream:
            return stream.read(1).lstrip() in (b"{", b"") and path.suffix.lower() != ".rrd"
    except OSError:
        return False


def find_stage(stages: Sequence[StageCounts], query: str, file: str, root_name: str) -> StageCounts:
    """The stage ``query`` names: its path, the root's name, or a unique stage name.

    Raises:
        ConfigError: No stage, or several stages, match (with the closest path).
    """
    for s in stages:
        if s.path == query or (not s.path and query == root_name):
            return s
    by_name = [s for s in stages if s.path and stage_name(s.path) == query]
    if len(by_name) == 1:
        return by_name[0]
    paths = [s.path for s in stages if s.path]
    if by_name:
        message = f"stage name '{query}' is ambiguous: " + ", ".join(s.path for s in by_name)
    elif "/" in query:
        message = unknown_name("stage", query, paths)
    else:
        names = {stage_name(p): p for p in paths}
        guess = closest(query, names)
        message = (
            f"unknown stage '{query}' (did you mean '{names[guess]}'?)"
            if guess is not None
            else unknown_name("stage", query, paths)
        )
    raise ConfigError([Diagnostic(file, 0, 0, "", message)])


def _failing(stages: Sequence[StageCounts]) -> StageCounts | None:
    return next((s for s in stages if s.num_solutions == 0 and s.num_failures > 0), None)


def inspect_file(path: str | os.PathLike[str], stage: str | None = None) -> list[str]:
    """The lines ``taskc inspect`` prints.

    Args:
        path: A recording (``.rrd``) or a solution file (``taskc.solution/2``).
        stage: A stage path (or unique name); None for the whole tree.

    Raises:
        ConfigError: The file is missing or invalid, or ``stage`` is unknown.
    """
    file = Path(path)
    if file.is_file() and _is_solution_file(file):
        return _inspect_solution_file(file, stage)
    return _inspect_recording(file, stage)


def _inspect_recording(file: Path, query: str | None) -> list[str]:
    from taskc.record.isolated_read import call_isolated
    from taskc.record.rrd_reader import read_recording

    summary = call_isolated(read_recording, str(file))
    if not summary.stages:
        raise ConfigError(
            [Diagnostic(str(file), 0, 0, "", "not a taskc plan recording: it holds no stage tree")]
        )
    if not summary.complete:
        message = (
            "truncated recording: its end (taskc's end marker, rerun's footer) is missing (the run "
            "writing it was stopped); plan again to replace it"
        )
        raise ConfigError([Diagnostic(str(file), 0, 0, "", message)])
    root = summary.task or "task"
    if query is None:
        lines = format_stage_tree(summary.stages, root_name=root).splitlines()
        lines.append("")
        lines.append(
            f"{len(summary.solutions)} solution(s) recorded on timelines "
            + (", ".join(s.timeline for s in summary.solutions) or "(none)")
        )
        failing = _failing(summary.stages)
        if failing is not None:
            comments = _distinct(
                a.comment for a in summary.attempts.get(failing.path, []) if a.failed
            )
            lines.append(f"failing stage: {failing.path or root} (0 ✓, {failing.num_failures} ✗)")
            lines.extend(f"  ✗ {c}" for c in comments[:5])
            lines.append(f"details: taskc inspect {file} '{failing.path or root}'")
        return lines
    found = find_stage(summary.stages, query, str(file), root)
    attempts = summary.attempts.get(found.path, [])
    lines = [
        f"{found.path or root}: {found.num_solutions} ✓, {found.num_failures} ✗, "
        f"{found.time_s:.3f} s" + (f" ({found.kind})" if found.kind else "")
    ]
    if not attempts:
        lines.append("  no attempts recorded")
        return lines
    lines.append(f"  {'attempt':>7}  {'':1} {'cost':>9}  comment")
    for a in attempts:
        mark = "✗" if a.failed else "✓"
        cost = "inf" if a.cost is None else f"{a.cost:.4g}"
        markers = ", ".join(f"{k} '{n}'" for k, n in a.markers)
        note = a.comment + (f"  [{markers}]" if markers else "")
        lines.append(f"  {a.index:>7}  {mark} {cost:>9}  {note}".rstrip())
    recorded = len(attempts)
    total = found.num_solutions + found.num_failures
    if recorded < total:
        lines.append(f"  ({total - recorded} attempts not recorded: capped, or silent failures)")
    lines.append(f"step through them on the 'attempt' timeline: taskc view {file}")
    return lines


def _distinct(comments: object) -> list[str]:
    seen: list[str] = []
    for c in comments:  # type: ignore[attr-defined]
        if c and c not in seen:
            seen.append(c)
    return seen


def _inspect_solution_file(file: Path, query: str | None) -> list[str]:
    from taskc.record.solution_file import read_solution_file

    document = read_solution_file(file)
    stats = document.statistics.stages if document.statistics is not None else []
    stages = [StageCounts(s.path, s.solutions, s.failures, s.time_s) for s in stats]
    root = document.task
    if query is None:
        lines = (
            format_stage_tree(stages, root_name=root).splitlines()
            if stages
            else ["(the file has no stage statistics)"]
        )
        lines.append("")
        lines.append(f"{len(document.solutions)} solution(s)")
        for i, solution in enumerate(document.solutions, 1):
            lines.append(
                f"  {i}: cost {solution.cost:.4g}, {solution.duration_s:.2f} s, "
                f"{len(solution.segments)} segments"
            )
        lines.append("failed attempts and their comments are in the recording (plan.rrd)")
        return lines
    if stages:
        found = find_stage(stages, query, str(file), root)
        path = found.path
        lines = [
            f"{path or root}: {found.num_solutions} ✓, {found.num_failures} ✗, {found.time_s:.3f} s"
        ]
    else:
        path = query
        lines = [path]
    rows = []
    for i, solution in enumerate(document.solutions, 1):
        for segment in solution.segments:
            if segment.stage == path:
                rows.append(
                    f"  solution {i}: cost {segment.cost:.4g}"
                    + (f": {segment.comment}" if segment.comment else "")
                )
    lines.extend(rows or ["  no segment of a full solution comes from this stage"])
    lines.append("failed attempts and their comments are in the recording (plan.rrd)")
    return lines
