"""Batch progress: a bar with counts and an ETA on a terminal, one line per variant in logs."""

from __future__ import annotations

import shutil
import time
from typing import TYPE_CHECKING, TextIO

from taskc.safetext import printable

if TYPE_CHECKING:
    from taskc.batch.results import BatchResult
    from taskc.batch.runner import Event, Tally


def _clock(seconds: float | None) -> str:
    if seconds is None:
        return "--:--"
    hours, rest = divmod(round(seconds), 3600)
    return f"{hours}:{rest // 60:02d}:{rest % 60:02d}" if hours else f"{rest // 60}:{rest % 60:02d}"


def _counts(tally: Tally) -> str:
    c = tally.counts
    return f"solved {c['solved']}  no solution {c['no_solution']}  error {c['error']}"


def outcome(row: dict[str, object]) -> str:
    """A row in words: ``solved (1 solution, cost 31.8, 1.70 s)``, ``no_solution: STAGE: why``."""
    status = row["status"]
    if status == "solved":
        n = row["solutions"]
        noun = "solution" if n == 1 else "solutions"
        return f"solved ({n} {noun}, cost {row['best_cost']:.4g}, {row['planning_time_s']:.2f} s)"
    if status == "no_solution":
        stage = row.get("failing_stage") or "no failing stage"
        comment = row.get("failure_comment")
        return f"no solution: {stage}" + (f": {comment}" if comment else "")
    return f"error: {row.get('error')}"


class BatchProgress:
    """Renders batch events on ``stream`` (stderr): live on a terminal, else line by line.

    Args:
        stream: Where to write.
        live: Redraw one status line (a terminal) instead of printing a line per variant.
        interval_s: Least time between two redraws of the live line.
    """

    def __init__(self, stream: TextIO, *, live: bool, interval_s: float = 0.2) -> None:
        self.stream = stream
        self.live = live
        self.interval_s = interval_s
        self._last = -float("inf")
        self._drawn = False

    def __call__(self, event: Event) -> None:
        """Handle one event of :func:`taskc.batch.runner.batch`."""
        tally = event.tally
        if event.kind == "begin":
            skipped = f", {tally.skipped} already complete" if tally.skipped else ""
            self._line(
                f"planning {tally.to_plan} of {tally.total} variants with {tally.workers} "
                f"worker{'s' if tally.workers != 1 else ''}{skipped}"
            )
        elif event.kind in ("retry", "interrupt"):
            self._line(event.message)
        elif event.kind == "finish" and event.row is not None:
            if not self.live:
                width = len(str(tally.to_plan))
                self._line(
                    f"[{tally.done:>{width}}/{tally.to_plan}] {event.row['id']} "
                    f"{outcome(event.row)}  ETA {_clock(tally.eta_s)}"
                )
            elif event.row["status"] == "error":
                self._line(f"{event.row['id']} {outcome(event.row)}")
        if self.live:
            self._draw(tally, force=event.kind != "start")

    def _line(self, text: str) -> None:
        self.clear()
        print(printable(text), file=self.stream, flush=True)

    def _draw(self, tally: Tally, *, force: bool) -> None:
        now = time.monotonic()
        if not force and now - self._last < self.interval_s:
            return
        self._last = now
        columns = shutil.get_terminal_size((100, 20)).columns
        text = (
            f" {tally.done}/{tally.to_plan}  {_counts(tally)}  "
            f"{_clock(tally.elapsed_s)} elapsed  ETA {_clock(tally.eta_s)}"
        )
        width = max(10, min(40, columns - len(text) - 3))
        filled = int(width * tally.done / tally.to_plan) if tally.to_plan else width
        bar = "[" + "#" * filled + "." * (width - filled) + "]"
        self.stream.write("\r\x1b[2K" + (bar + text)[: columns - 1])
        self.stream.flush()
        self._drawn = True

    def clear(self) -> None:
        """Erase the live line (before other output)."""
        if self._drawn:
            self.stream.write("\r\x1b[2K")
            self.stream.flush()
            self._drawn = False


def summary(result: BatchResult) -> str:
    """The last lines of ``taskc batch``: counts, time and throughput."""
    c = result.counts()
    head = (
        f"{result.total} variants: {c['solved']} solved, {c['no_solution']} no solution, "
        f"{c['error']} error"
    )
    missing = result.total - len(result.rows)
    if missing:
        head += f", {missing} not planned yet"
    rate = (
        f"planned {result.planned} in {result.elapsed_s:.1f} s "
        f"({result.throughput:.2f} variants/s, {result.workers} {result.executor} "
        f"worker{'s' if result.workers != 1 else ''})"
    )
    if result.skipped:
        rate += f"; {result.skipped} were already complete"
    return f"{head}\n{rate}\nresults: {result.out / 'results.jsonl'}"
