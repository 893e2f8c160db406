"""The planning progress reports: the live tree on a terminal and plain lines for logs."""

from __future__ import annotations

import io
from collections.abc import Sequence
from dataclasses import dataclass, field

import pytest

from taskc.cli.progress import PlainProgress, TreeProgress, make_progress
from taskc.core.report import StageStatistics
from taskc.record.stage_tree import format_stage_tree


def row(path: str, solutions: int, failures: int, time_s: float) -> StageStatistics:
    name = path.rsplit("/", 1)[-1] or "task"
    depth = path.count("/") + 1 if path else 0
    return StageStatistics(
        path, path, name, "stage", "→ →", depth, solutions, failures, time_s, solutions + failures
    )


@dataclass
class FakeTask:
    name: str = "task"
    num_solutions: int = 0
    rows: list[StageStatistics] = field(default_factory=list)

    def statistics(self) -> list[StageStatistics]:
        return list(self.rows)


def tree(stats: Sequence[StageStatistics], root: str) -> str:
    return format_stage_tree(stats, root_name=root)


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_a_terminal_gets_the_live_tree_and_a_log_gets_lines(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setenv("TERM", "xterm")
    assert isinstance(make_progress(Terminal(), tree), TreeProgress)
    assert isinstance(make_progress(io.StringIO(), tree), PlainProgress)
    assert isinstance(make_progress(io.StringIO(), tree, live=True), TreeProgress)
    monkeypatch.setenv("TERM", "dumb")
    assert isinstance(make_progress(Terminal(), tree), PlainProgress)


def test_the_live_tree_redraws_in_place_and_is_erased_at_the_end() -> None:
    stream = Terminal()
    progress = TreeProgress(stream, tree, interval_s=0.0)
    task = FakeTask(rows=[row("", 0, 0, 0.0), row("grasp", 2, 3, 0.5)])
    progress(task)
    first = stream.getvalue()
    assert first.startswith("planning 'task': ")
    assert "grasp" in first and "\x1b[" not in first
    drawn = len(first.splitlines())
    progress(task)
    assert f"\x1b[{drawn}F\x1b[J" in stream.getvalue()[len(first) :]
    progress.finish()
    assert stream.getvalue().endswith(f"\x1b[{drawn}F\x1b[J")


def test_the_live_tree_is_throttled() -> None:
    stream = Terminal()
    progress = TreeProgress(stream, tree, interval_s=60.0)
    task = FakeTask(rows=[row("", 0, 0, 0.0)])
    progress(task)
    size = len(stream.getvalue())
    progress(task)
    assert len(stream.getvalue()) == size


def test_a_tall_tree_is_cut_to_the_terminal(monkeypatch: pytest.MonkeyPatch) -> None:
    import os

    monkeypatch.setattr("shutil.get_terminal_size", lambda fallback: os.terminal_size((80, 10)))
    stream = Terminal()
    rows = [row("", 0, 0, 0.0), *(row(f"stage {i}", 0, 0, 0.0) for i in range(30))]
    TreeProgress(stream, tree, interval_s=0.0)(FakeTask(rows=rows))
    lines = stream.getvalue().splitlines()
    assert len(lines) <= 10
    assert lines[-1].strip().startswith("…") and "more stage(s)" in lines[-1]


def test_plain_lines_report_the_first_solution_at_once() -> None:
    stream = io.StringIO()
    progress = PlainProgress(stream, interval_s=60.0)
    task = FakeTask(rows=[row("", 0, 0, 0.0), row("pick", 0, 0, 0.2), row("pick/ik", 0, 4, 0.15)])
    progress(task)  # the first call always reports
    progress(task)  # nothing new, within the interval: silent
    task.num_solutions = 1
    progress(task)
    task.num_solutions = 2
    progress(task)  # a second new solution within a second: silent
    lines = stream.getvalue().splitlines()
    assert len(lines) == 2
    assert lines[0].endswith("0 solutions, 4 failures; busiest: pick/ik (0.1 s)")
    assert "] 1 solution, 4 failures" in lines[1]
