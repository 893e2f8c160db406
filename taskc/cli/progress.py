"""Live planning progress: a refreshing stage tree on a terminal, plain lines in CI logs."""

from __future__ import annotations

import os
import shutil
import time
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, TextIO

from taskc.pipeline.task import PlanProgress
from taskc.safetext import printable

if TYPE_CHECKING:
    from taskc.core.report import StageStatistics

__all__ = ["PlainProgress", "Progress", "TreeProgress", "make_progress"]

TreeFormatter = Callable[["Sequence[StageStatistics]", str], str]
"""``(statistics, root name) -> text`` of the stage tree, one line per stage."""


PlannedTask = PlanProgress
"""What progress reports read from the task being planned (the API's progress callback)."""


class Progress:
    """Base of the progress reports: a ``progress`` callback of ``Task.plan``, throttled.

    Args:
        stream: Where to write (stderr, so that stdout keeps the results).
        interval_s: Least time between two updates.
    """

    def __init__(self, stream: TextIO, interval_s: float) -> None:
        self.stream = stream
        self.interval_s = interval_s
        self.started = time.perf_counter()
        self._last = -float("inf")

    def __call__(self, task: PlannedTask) -> None:
        """Called after each planning iteration; updates at most every ``interval_s``."""
        now = time.perf_counter()
        if self._due(task, now):
            self._last = now
            self.update(task, now - self.started)

    def _due(self, task: PlannedTask, now: float) -> bool:
        return now - self._last >= self.interval_s

    def update(self, task: PlannedTask, elapsed_s: float) -> None:
        """Show the current state (override)."""

    def finish(self) -> None:
        """Planning ended: leave the terminal clean for the final report (override)."""


class TreeProgress(Progress):
    """One line per stage (✓ solutions, ✗ failures, time), redrawn in place on a terminal.

    Args:
        stream: A terminal.
        formatter: Makes the tree text from the statistics.
        interval_s: Least time between two redraws.
    """

    def __init__(self, stream: TextIO, formatter: TreeFormatter, interval_s: float = 0.1) -> None:
        super().__init__(stream, interval_s)
        self.formatter = formatter
        self._drawn = 0

    def update(self, task: PlannedTask, elapsed_s: float) -> None:
        """Redraw the tree with a status line on top, cut to the terminal's height."""
        height = shutil.get_terminal_size((100, 24)).lines
        width = shutil.get_terminal_size((100, 24)).columns
        status = f"planning {task.name!r}: {elapsed_s:.1f} s, {task.num_solutions} solution(s)"
        tree = self.formatter(task.statistics(), task.name).splitlines()
        room = max(3, height - 2)
        if len(tree) > room:
            hidden = len(tree) - room + 1
            tree = [*tree[: room - 1], f"  … {hidden} more stage(s)"]
        lines = [status, *tree]
        self._erase()
        self.stream.write("".join(f"{printable(line)[:width]}\n" for line in lines))
        self.stream.flush()
        self._drawn = len(lines)

    def _erase(self) -> None:
        if self._drawn:
            # Up to the first drawn line, then clear everything below it.
            self.stream.write(f"\x1b[{self._drawn}F\x1b[J")

    def finish(self) -> None:
        """Remove the live tree; the final report replaces it."""
        self._erase()
        self.stream.flush()
        self._drawn = 0


class PlainProgress(Progress):
    """Plain lines for logs: on the first solution, on new ones (once a second), else every 5 s.

    A line names the elapsed time, the solutions so far, the failed attempts of the
    leaf stages and the leaf stage that has spent the most time: ``[   2.0 s] 3 solutions, 41
    failures; busiest: pick object/grasp pose IK (1.2 s)``.

    Args:
        stream: Where to write.
        interval_s: Seconds between two lines without a new solution.
    """

    def __init__(self, stream: TextIO, interval_s: float = 5.0) -> None:
        super().__init__(stream, interval_s)
        self._solutions = 0

    def _due(self, task: PlannedTask, now: float) -> bool:
        found = task.num_solutions
        if found != self._solutions and (self._solutions == 0 or now - self._last >= 1.0):
            return True  # the first solution at once, later ones at most once a second
        return super()._due(task, now)

    def update(self, task: PlannedTask, elapsed_s: float) -> None:
        """Write one line."""
        self._solutions = task.num_solutions
        stats = task.statistics()
        parents = {s.path.rpartition("/")[0] for s in stats if s.path}
        leaves = [s for s in stats if s.path and s.path not in parents]
        failures = sum(s.num_failures for s in leaves)
        busiest = max(leaves, key=lambda s: s.time_s, default=None)
        where = f"; busiest: {printable(busiest.path)} ({busiest.time_s:.1f} s)" if busiest else ""
        noun = "solution" if self._solutions == 1 else "solutions"
        self.stream.write(
            f"[{elapsed_s:7.1f} s] {self._solutions} {noun}, {failures} failures{where}\n"
        )
        self.stream.flush()


def make_progress(
    stream: TextIO, formatter: TreeFormatter, *, live: bool | None = None
) -> Progress:
    """The live tree on a terminal, plain lines otherwise.

    Args:
        stream: Where progress goes.
        formatter: Makes the tree text (for the live display).
        live: Force one kind (None: a terminal gets the live tree, unless ``TERM=dumb``).
    """
    if live is None:
        isatty = getattr(stream, "isatty", None)
        terminal = bool(isatty()) if callable(isatty) else False
        live = terminal and os.environ.get("TERM", "") != "dumb"  # a dumb one cannot redraw
    return TreeProgress(stream, formatter) if live else PlainProgress(stream)
