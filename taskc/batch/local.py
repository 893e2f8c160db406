"""The default executor: a pool of local worker processes, one job at a time each.

Workers are started with ``spawn`` (a fresh interpreter, no state inherited
from the driver), load the task's robot once and keep it for their life. The
driver talks to each worker over its own pipe and watches its process, so a
worker that dies or hangs costs only the attempt it was running: it is killed
(SIGKILL) and replaced by a fresh one. Workers ignore SIGINT: Ctrl-C at a
terminal reaches the whole process group, and the driver alone decides what
stops.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import multiprocessing.connection
import os
import signal
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass
from multiprocessing.connection import Connection
from typing import Any

from taskc.batch.executor import Executor, died_message
from taskc.batch.jobs import Attempt, Job
from taskc.errors import TaskcError

THREAD_LIMITS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
"""Thread pools of numerical libraries, held to one thread per worker (as Ray does)."""

MAX_START_FAILURES = 3
"""Workers that may die before taking their first job, in a row, before the batch stops."""


def _worker_main(conn: Connection, task: str) -> None:
    """A worker process: preload the robot, then plan the jobs the driver sends."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    from taskc.batch.jobs import run_job
    from taskc.batch.variant import preload

    preload(task)
    conn.send(("ready", os.getpid()))
    while True:
        try:
            job = conn.recv()
        except (EOFError, OSError):
            return  # the driver is gone
        if job is None:
            return
        conn.send(("start", os.getpid()))
        conn.send(("done", run_job(job)))


@contextlib.contextmanager
def _child_settings() -> Iterator[None]:
    """While a child starts: SIGINT ignored and one-thread numerics, which it inherits.

    The parallelism of a batch is its processes; a numerical thread pool per
    worker would only make the workers compete for the same cores.
    """
    saved = {name: os.environ.get(name) for name in THREAD_LIMITS}
    for name in THREAD_LIMITS:
        os.environ.setdefault(name, "1")
    main = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN) if main else None
    try:
        yield
    finally:
        if main:
            signal.signal(signal.SIGINT, previous)
        for name, value in saved.items():
            if value is None:
                os.environ.pop(name, None)


@dataclass
class _Worker:
    process: Any
    conn: Connection
    job: Job | None = None
    deadline: float | None = None
    started: bool = False
    ready: bool = False


class LocalExecutor(Executor):
    """A pool of ``workers`` local processes (see the module docstring)."""

    name = "local"

    def start(self, task: str) -> None:
        """Start the worker processes."""
        self.task = task
        self.context = multiprocessing.get_context("spawn")
        self.pool = [self._spawn() for _ in range(self.workers)]
        self.start_failures = 0

    def _spawn(self) -> _Worker:
        parent, child = self.context.Pipe()
        process = self.context.Process(
            target=_worker_main, args=(child, self.task), name="taskc-batch-worker", daemon=True
        )
        with _child_settings():
            process.start()
        child.close()
        return _Worker(process, parent)

    def idle(self) -> int:
        """Workers without a job."""
        return sum(1 for w in self.pool if w.job is None)

    def submit(self, job: Job) -> None:
        """Send ``job`` to an idle worker."""
        worker = next(w for w in self.pool if w.job is None)
        worker.job, worker.started, worker.deadline = job, False, None
        with contextlib.suppress(OSError):  # it died: wait() sees its sentinel
            worker.conn.send(job)

    def wait(self, timeout: float) -> list[Attempt]:
        """Attempts finished within ``timeout`` s; dead or overdue workers are replaced."""
        busy = [w for w in self.pool if w.job is not None]
        if not busy:
            time.sleep(min(timeout, 0.05))
            return []
        now = time.monotonic()
        deadlines = [w.deadline for w in busy if w.deadline is not None]
        if deadlines:
            timeout = max(0.0, min(timeout, min(deadlines) - now))
        handles: list[Any] = [w.conn for w in busy] + [w.process.sentinel for w in busy]
        multiprocessing.connection.wait(handles, timeout)
        done: list[Attempt] = []
        for worker in busy:
            attempt = self._poll(worker)
            if attempt is not None:
                done.append(attempt)
        return done

    def _poll(self, worker: _Worker) -> Attempt | None:
        """Read ``worker``'s messages; an attempt when its job ended (well or not)."""
        job = worker.job
        assert job is not None
        try:
            while worker.conn.poll():
                kind, value = worker.conn.recv()
                if kind == "ready":
                    worker.ready = True
                    self.start_failures = 0
                elif kind == "start":
                    worker.started = True
                    if self.limit_s is not None:
                        worker.deadline = time.monotonic() + self.limit_s
                    if self.on_start is not None:
                        self.on_start(job, {"host": os.uname().nodename, "pid": value})
                elif kind == "done":
                    worker.job = None
                    attempt: Attempt = value
                    if attempt.failure is not None:
                        self._replace(worker)  # a fresh worker for the retry
                    return attempt
        except (EOFError, OSError):
            pass  # it died: the sentinel says so below
        if not worker.process.is_alive():
            return self._died(worker, job)
        if worker.deadline is not None and time.monotonic() > worker.deadline:
            pid = worker.process.pid
            self._replace(worker)
            return Attempt(job, None, {}, self._killed_message(), {"pid": pid}, self.limit_s or 0)
        return None

    def _died(self, worker: _Worker, job: Job) -> Attempt | None:
        worker.process.join(1.0)
        message = died_message(worker.process.exitcode)
        pid = worker.process.pid
        started, ready = worker.started, worker.ready
        fresh = self._replace(worker)
        if not ready:
            self.start_failures += 1
            if self.start_failures >= MAX_START_FAILURES:
                raise TaskcError(
                    f"worker processes cannot start: {MAX_START_FAILURES} in a row died "
                    f"before planning anything ({message.removeprefix('its ')}); a script "
                    "that calls taskc.batch must do so under 'if __name__ == \"__main__\":' "
                    "(workers are started with spawn and import the script)"
                )
        if not started:  # the job never ran: give it to the fresh worker
            fresh.job = job
            with contextlib.suppress(OSError):
                fresh.conn.send(job)
            return None
        return Attempt(job, None, {}, message, {"pid": pid}, 0.0)

    def _replace(self, worker: _Worker) -> _Worker:
        """Kill ``worker`` (if alive) and put a fresh one in its place."""
        _kill(worker)
        fresh = self._spawn()
        self.pool[self.pool.index(worker)] = fresh
        return fresh

    def close(self, *, now: bool = False) -> None:
        """Stop every worker; ``now`` kills them (their jobs are lost)."""
        for worker in self.pool:
            if now or worker.job is not None:
                _kill(worker)
                continue
            with contextlib.suppress(OSError):
                worker.conn.send(None)
        for worker in self.pool:
            worker.process.join(5.0)
            if worker.process.is_alive():
                _kill(worker)
            worker.conn.close()
        self.pool = []


def _kill(worker: _Worker) -> None:
    if worker.process.is_alive():
        with contextlib.suppress(OSError):
            os.kill(worker.process.pid, signal.SIGKILL)
    worker.process.join(5.0)
