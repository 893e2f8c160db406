"""``taskc.batch``: plan every variant of a sweep, resumably and fault-isolated.

The runner checks the sweep and the task before anything plans, skips the
variants already complete in the output directory, hands the others to an
executor (a local process pool, or Ray) and writes each result as it comes:
the variant's files first, then its row in ``results.jsonl``. An attempt that
raises, runs past its time limit or whose worker dies is retried once in a
fresh worker, then recorded as ``error``.

Ctrl-C (SIGINT) stops handing out variants and lets the running ones finish; a
second Ctrl-C, or SIGTERM, stops at once and drops the running attempts. A
rerun of the same batch plans only what is missing.
"""

from __future__ import annotations

import dataclasses
import os
import signal
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from types import FrameType
from typing import Any, Literal

from taskc.batch.executor import Executor
from taskc.batch.jobs import Attempt, Job
from taskc.batch.results import (
    STATUSES,
    BatchResult,
    append_row,
    is_complete,
    line_ids,
    read_rows,
    rewrite_rows,
    write_files,
)
from taskc.batch.sweep import Sweep, Variant, load_sweep
from taskc.errors import ConfigError, TaskcError

GRACE_S = 30.0
"""Seconds an attempt may run past its planning timeout (compiling, writing) before it is killed."""

MAX_ATTEMPTS = 2
"""Attempts per variant: the first, and one retry in a fresh worker."""


@dataclass
class Tally:
    """How far a batch is.

    Attributes:
        total: Variants in the sweep.
        skipped: Variants complete before this run.
        to_plan: Variants this run plans.
        done: Variants this run has finished.
        counts: Finished variants of this run per status.
        started_at: ``time.monotonic()`` when planning began.
        workers: Worker processes.
    """

    total: int
    skipped: int
    to_plan: int
    workers: int
    done: int = 0
    counts: dict[str, int] = field(default_factory=lambda: dict.fromkeys(STATUSES, 0))
    started_at: float = field(default_factory=time.monotonic)

    @property
    def elapsed_s(self) -> float:
        """Seconds since planning began."""
        return time.monotonic() - self.started_at

    @property
    def eta_s(self) -> float | None:
        """Estimated seconds left (None before the first variant finished)."""
        if not self.done:
            return None
        return self.elapsed_s / self.done * (self.to_plan - self.done)


@dataclass(frozen=True)
class Event:
    """Something the batch did, for a progress display.

    Attributes:
        kind: ``begin``, ``start`` (a worker took a variant), ``retry``, ``finish``
            (a variant's row is written) or ``interrupt``.
        tally: The state after the event.
        job: The variant's job (``start``, ``retry``, ``finish``).
        row: The row written (``finish``).
        worker: ``{host, pid}`` of the worker (``start``).
        message: What happened, in words (``retry``, ``interrupt``).
    """

    kind: Literal["begin", "start", "retry", "finish", "interrupt"]
    tally: Tally
    job: Job | None = None
    row: dict[str, Any] | None = None
    worker: dict[str, Any] | None = None
    message: str = ""


Progress = Callable[[Event], None]


class _Stop:
    """SIGINT and SIGTERM while a batch runs: a flag, never an exception."""

    def __init__(self, notify: Callable[[str], None]) -> None:
        self.requests = 0
        self.now = False
        self.notify = notify
        self._previous: dict[int, Any] = {}

    def __call__(self, signum: int, frame: FrameType | None) -> None:
        self.requests += 1
        if signum == signal.SIGTERM or self.requests > 1:
            self.now = True
            self.notify("stopping now: the running variants are dropped")
        else:
            self.notify(
                "interrupted: finishing the running variants (Ctrl-C again to stop now); "
                "rerun the same command to resume"
            )

    def __enter__(self) -> _Stop:
        if threading.current_thread() is threading.main_thread():
            for signum in (signal.SIGINT, signal.SIGTERM):
                self._previous[signum] = signal.signal(signum, self)
        return self

    def __exit__(self, *exc: object) -> None:
        for signum, handler in self._previous.items():
            signal.signal(signum, handler)


def batch(
    sweep: str | os.PathLike[str] | Sweep,
    out: str | os.PathLike[str],
    *,
    jobs: int | None = None,
    ray: str | None = None,
    max_solutions: int | None = None,
    timeout: float | None = None,
    record: bool = False,
    retry_errors: bool = False,
    grace_s: float = GRACE_S,
    progress: Progress | None = None,
) -> BatchResult:
    """Plan every variant of a sweep; write ``out/<id>/solution.json`` and ``out/results.jsonl``.

    Args:
        sweep: A sweep file (or a loaded sweep).
        out: The output directory (created if needed); rerunning into it resumes.
        jobs: Worker processes (default: the CPUs of this machine, or of the Ray cluster).
        ray: ``"auto"`` to start a local Ray instance, or the address of a cluster to join;
            None for the local process pool.
        max_solutions: Solutions per variant (default: the sweep's, else the task's).
        timeout: Planning time limit per variant in s (default: the sweep's, else the
            task's). An attempt is killed ``grace_s`` after it.
        record: Also write each variant's ``plan.rrd``.
        retry_errors: Plan again the variants recorded as ``error``.
        grace_s: Seconds an attempt may run past its planning timeout.
        progress: Called with every :class:`Event`, in this thread.

    Returns:
        The rows of every variant that has one, in sweep order.

    Raises:
        ConfigError: The sweep, its task or the output directory is invalid (nothing planned).
        TaskcError: The executor cannot start.
    """
    loaded = sweep if isinstance(sweep, Sweep) else load_sweep(sweep)
    target = Path(out)
    task_timeout = _check_task(loaded)
    _check_out(target)
    limit = max_solutions if max_solutions is not None else loaded.max_solutions
    budget = timeout if timeout is not None else loaded.timeout
    effective = budget if budget is not None else task_timeout
    rows = read_rows(target)
    _check_same_sweep(target, loaded.variants, rows)
    todo = [
        v
        for v in loaded.variants
        if v.id not in rows
        or not is_complete(target, rows[v.id], record=record, retry_errors=retry_errors)
    ]
    workers = max(1, min(jobs or os.cpu_count() or 1, len(todo) or 1))
    tally = Tally(len(loaded.variants), len(loaded.variants) - len(todo), len(todo), workers)
    emit = progress or (lambda event: None)
    runner = _Run(target, tally, emit, rows)
    executor: Executor
    if ray is not None:
        from taskc.batch.ray_executor import RayExecutor

        executor = RayExecutor(jobs, None, runner.started, address=ray)
    else:
        from taskc.batch.local import LocalExecutor

        executor = LocalExecutor(workers, None, runner.started)
    executor.limit_s = effective + grace_s if effective is not None else None
    # absolute paths: a Ray worker may run in another directory, or on another machine
    task_file = str(loaded.task.resolve())
    queue = deque(
        Job(v, task_file, limit, budget, record, str(target.resolve() / v.id)) for v in todo
    )
    started = time.monotonic()
    interrupted = runner.run(executor, queue, task_file) if todo else False
    ordered = [rows[v.id] for v in loaded.variants if v.id in rows]
    if not interrupted and line_ids(target) != [r["id"] for r in ordered]:
        rewrite_rows(target, ordered)  # one line per variant, in sweep order
    return BatchResult(
        out=target,
        rows=ordered,
        total=len(loaded.variants),
        planned=tally.done,
        skipped=tally.skipped,
        elapsed_s=time.monotonic() - started,
        interrupted=interrupted,
        executor=executor.name,
        workers=executor.workers,
    )


class _Run:
    """The dispatch loop of one batch run."""

    def __init__(
        self, out: Path, tally: Tally, emit: Progress, rows: dict[str, dict[str, Any]]
    ) -> None:
        self.out = out
        self.tally = tally
        self.emit = emit
        self.rows = rows
        self.failures: dict[str, list[str]] = {}

    def started(self, job: Job, worker: dict[str, Any]) -> None:
        self.emit(Event("start", self.tally, job=job, worker=worker))

    def run(self, executor: Executor, queue: deque[Job], task: str) -> bool:
        """Plan the queue; True when stopped by a signal before it was done."""
        stop = _Stop(lambda message: self.emit(Event("interrupt", self.tally, message=message)))
        running = 0
        with stop:
            executor.start(task)
            self.tally.workers = executor.workers
            self.tally.started_at = time.monotonic()
            self.emit(Event("begin", self.tally))
            try:
                while (queue and not stop.requests) or running:
                    if stop.now:
                        break
                    while queue and not stop.requests and executor.idle():
                        executor.submit(queue.popleft())
                        running += 1
                    for attempt in executor.wait(0.25):
                        running -= 1
                        retry = self.finished(attempt)
                        if retry is not None:
                            queue.appendleft(retry)
            finally:
                executor.close(now=stop.now or bool(running))
        return bool(stop.requests) and (bool(queue) or running > 0)

    def finished(self, attempt: Attempt) -> Job | None:
        """Record an attempt's result; the job to retry when it failed the first time."""
        job = attempt.job
        if attempt.failure is not None:
            self.failures.setdefault(job.variant.id, []).append(attempt.failure)
            if job.attempt < MAX_ATTEMPTS:
                message = (
                    f"variant {job.variant.id}: attempt {job.attempt} failed ({attempt.failure}); "
                    "retrying in a fresh worker"
                )
                self.emit(Event("retry", self.tally, job=job, message=message))
                return dataclasses.replace(job, attempt=job.attempt + 1)
        row = _row(job.variant, attempt, self.failures.get(job.variant.id, []))
        write_files(Path(job.out_dir), attempt.files)
        append_row(self.out, row)
        self.rows[row["id"]] = row
        self.tally.done += 1
        self.tally.counts[row["status"]] += 1
        self.emit(Event("finish", self.tally, job=job, row=row))
        return None


def _row(variant: Variant, attempt: Attempt, failures: list[str]) -> dict[str, Any]:
    row: dict[str, Any] = {"id": variant.id, "parameters": variant.parameters, "seed": variant.seed}
    if attempt.row is not None:
        row.update(attempt.row)
    else:
        said = "; ".join(f"attempt {i + 1}: {text}" for i, text in enumerate(failures))
        row.update(status="error", solutions=0, error=said)
    row["attempts"] = attempt.job.attempt
    row["duration_s"] = round(attempt.duration_s, 3)
    row["worker"] = attempt.worker
    return row


def _check_task(sweep: Sweep) -> float | None:
    """Validate the task with its default parameters; its timeout. Raises ConfigError."""
    from taskc.compiler.validation import validate_task_file
    from taskc.spec import load_task
    from taskc.spec.trust import plugins_trusted

    diagnostics = validate_task_file(sweep.task, trust_plugins=plugins_trusted(running=True))
    errors = [d for d in diagnostics if d.severity == "error"]
    if errors:
        raise ConfigError(errors)
    return load_task(sweep.task, trust_plugins=plugins_trusted(running=True)).spec.timeout


def _check_out(out: Path) -> None:
    """``out`` is (or can be made) a writable directory. Raises ConfigError."""
    if out.exists() and not out.is_dir():
        raise ConfigError(f"--out: '{out}' exists and is not a directory; nothing planned")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ConfigError(f"--out: cannot create '{out}': {exc.strerror or exc}") from None
    if not os.access(out, os.W_OK):
        raise ConfigError(f"--out: cannot write to '{out}'; nothing planned")


def _check_same_sweep(out: Path, variants: list[Variant], rows: dict[str, dict[str, Any]]) -> None:
    """The rows already in ``out`` belong to this sweep (same ids, values and seeds)."""
    known = {v.id: v for v in variants}
    for row_id, row in rows.items():
        variant = known.get(row_id)
        if variant is None:
            raise TaskcError(
                f"{out}: variant '{row_id}' of results.jsonl is not in this sweep: the directory "
                "holds another sweep's results; use another --out"
            )
        if row.get("parameters") != variant.parameters or row.get("seed") != variant.seed:
            raise TaskcError(
                f"{out}: variant {row_id} was planned with parameters {row.get('parameters')} "
                f"and seed {row.get('seed')}, but this sweep gives {variant.parameters} and seed "
                f"{variant.seed}: the directory holds another sweep's results; use another --out"
            )
