"""ProcessExecutor: plan one task's stage jobs ahead of time in worker processes.

The scheduler (MTC's, unchanged) keeps running in this process. Before each
of its iterations the executor hands upcoming jobs of parallel-safe stages
(IK per target, each motion from a state, each connect pair) to idle
workers; when the scheduler reaches a job, the executor applies the worker's
result — waiting for it if needed, or computing the job here when no worker
is left.

There are two kinds of workers. ``jobs`` of them compute guessed jobs ahead,
at a lower CPU priority (nice ``AHEAD_NICENESS``); one more, at normal
priority, computes the job the scheduler waits for when no worker has it yet.
So that job does not queue behind guesses: the kernel gives its core to it
and lets the guesses have the rest (on 2 cores, ``pick_place``: 10 solutions
6 % and the first solution 4 % sooner than with ``jobs`` equal workers).

Because a parallel-safe job is a pure function of its inputs and the seed
(:mod:`taskc.core.jobs`), the search finds the same solutions, in the same
order, with any number of workers; the workers only change how soon each
result is there.

Workers are forked (the task's tree, robot and collision worlds are then
shared copy-on-write, loaded once); they ignore SIGINT, and ``close`` ends
them at once, so Ctrl-C, a timeout or enough solutions stop them promptly.

Given a ``recompile`` function, the workers outlive a plan: ``detach`` ends
the workers still busy (or, after enough solutions, lets the guessing ones
finish) and ``prepare`` tells the others the next plan's seed; each compiles
that tree itself while the scheduler compiles its own, and its layout is
checked against the tree ``attach`` gives. A fresh fork first pays for every
page it writes (copy-on-write: in the first job of a fresh worker, 40–60 ms
on this 2-core machine against 3.5 ms for the same job in a warm process),
so later plans of the same task start warm.
"""

from __future__ import annotations

import multiprocessing
import os
import pickle
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from multiprocessing.process import BaseProcess
from types import TracebackType
from typing import Any

from taskc.core.jobs import Job, replay
from taskc.core.stage import Preempted, Stage
from taskc.core.task import Task
from taskc.parallel.wire import WorldTokens, dump_job, load_reply
from taskc.parallel.worker import layout, numerics, serve
from taskc.robot.model import RobotModel

__all__ = ["ProcessExecutor", "Recompile", "default_jobs"]

Recompile = Callable[[int], tuple[Task, RobotModel | None]]
"""The task's tree compiled anew for a seed, and the robot of its scenes."""

_POLL_S = 0.05
"""How often a wait for a result looks at Ctrl-C and the deadline."""

_DEPTH = 1
"""Jobs a worker holds at most. With 2 (the next job waiting in its pipe, so that a worker
never idles while the scheduler is busy) the search was slower on 2 cores (2026-12-22,
``bench/bench_parallel.py``: first solution 0.49×, 10 solutions 0.97× of serial, against
0.75× and 1.3× with 1): a job the scheduler needs then waits behind a guessed one."""

AHEAD_NICENESS = 10
"""How much lower the CPU priority of the workers computing ahead is (``nice``): the
worker the scheduler waits on gets about 90 % of a core they share. Lowering one's own
priority needs no privilege; 19, the lowest, was no faster than 8 (2026-12-22,
``pick_place`` 10 solutions) and would starve the guesses on a machine busy with other
work."""

_QUEUED_BYTES = 48 * 1024
"""A job is queued behind another only if it fits in the pipe's buffer (64 KiB on Linux):
the scheduler's write then never blocks while the worker blocks writing its reply."""


def default_jobs() -> int:
    """The number of cores this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


@dataclass(eq=False)
class _Worker:
    process: BaseProcess
    conn: Connection
    known: set[int] = field(default_factory=set)
    in_flight: list[int] = field(default_factory=list)
    alive: bool = True
    ahead: bool = True  # computes guessed jobs; False: the jobs the scheduler waits for
    plan: int = 0  # the id of the last plan message sent (negative; 0: none)


@dataclass(eq=False)
class _Pending:
    stage: Stage
    job: Job
    worker: _Worker | None
    reply: bytes | None = None
    failed: bool = False


class ProcessExecutor:
    """Computes parallel-safe stage jobs of ``task`` in forked worker processes.

    Use as a context manager around ``task.plan``; it attaches itself to the
    task on entry and ends the workers on exit::

        with ProcessExecutor(task, robot, jobs=2):
            task.plan(max_solutions=10)

    Args:
        task: The task (initialized on entry if it is not yet).
        robot: The robot the task's scenes belong to (None for robot-free trees).
        jobs: Number of worker processes computing ahead (at least 1); one more
            computes the jobs the scheduler waits for.
        recompile: The task's tree compiled anew for a seed (a tree like
            ``task``'s) and its robot; lets :meth:`prepare` reuse the workers for a
            later plan.

    Attributes:
        jobs_remote: Jobs whose results came from a worker.
        jobs_local: Jobs computed in this process (no free worker, or a worker failed).
        jobs_wasted: Results computed ahead of time that the search never needed.
        worker_peak_rss: Peak resident memory (bytes) of each worker, read when
            the workers are ended (Linux only; empty elsewhere).
    """

    def __init__(
        self,
        task: Task | None,
        robot: RobotModel | None,
        jobs: int,
        *,
        recompile: Recompile | None = None,
    ) -> None:
        if jobs < 1:
            raise ValueError(f"jobs must be at least 1, not {jobs}")
        self.task: Task | None = task
        self.robot = robot
        self.num_workers = jobs
        self.recompile = recompile
        self.jobs_remote = 0
        self.jobs_local = 0
        self.jobs_wasted = 0
        self.worker_peak_rss: list[int] = []
        self._workers: list[_Worker] = []
        self._pending: dict[Any, _Pending] = {}
        self._by_id: dict[int, tuple[Any, _Pending]] = {}
        self._urgent: list[tuple[Any, _Pending]] = []
        self._consumed: dict[Any, Job] = {}  # keeps ids of consumed jobs from being reused
        self._next_id = 0
        self._next_control = -1
        self._layout: tuple[str, ...] = ()
        self._tokens = WorldTokens()
        self._index: dict[int, int] = {}
        self._safe: list[Stage] = []
        self._handed_out: Counter[int] = Counter()  # pending jobs per stage (by id)
        self._deadline: float | None = None
        self._enough = 0  # the solutions that end the current run (0: exhaustive)

    # --------------------------------------------------------------- lifecycle
    def __enter__(self) -> ProcessExecutor:
        self.start()
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()

    def start(self) -> None:
        """Initialize the task, fork the workers and attach to the task."""
        if self.task is None:
            raise ValueError("start needs a task; use prepare and attach without one")
        self._attach(self.task)
        numerics()  # found here once, not in every worker
        for i in range(self.num_workers + 1):
            self._fork(ahead=i > 0)

    def prepare(self, seed: int) -> None:
        """Announce the next plan: every worker compiles the task's tree for ``seed``.

        Call it before this process compiles its own tree (the workers compile
        meanwhile), then :meth:`attach` that tree. Workers that were ended are
        forked again, without a tree: they compile theirs from the message too.
        Each answers with its tree's layout; one that differs from the
        attached tree's is ended.

        Raises:
            ValueError: The executor has no ``recompile`` function.
        """
        if self.recompile is None:
            raise ValueError("prepare needs the recompile function the workers build trees with")
        numerics()  # found here once, not in every worker
        self._workers = [w for w in self._workers if w.alive]
        if not any(not w.ahead for w in self._workers):
            self._fork(ahead=False, tree=False)
        while sum(w.ahead for w in self._workers) < self.num_workers:
            self._fork(ahead=True, tree=False)
        message = pickle.dumps(("plan", seed))
        self._tokens = WorldTokens()  # a worker forgets its worlds with the message
        for worker in self._workers:
            worker.known = set()
            control = self._next_control
            self._next_control -= 1
            try:
                worker.conn.send_bytes(control.to_bytes(8, "little", signed=True) + message)
            except OSError:
                self._retire(worker)
                continue
            worker.in_flight.append(control)
            worker.plan = control
        self._workers = [w for w in self._workers if w.alive]

    def attach(self, task: Task, robot: RobotModel | None) -> None:
        """Plan ``task`` (this process's compile of the tree announced by :meth:`prepare`)."""
        self.robot = robot
        self._attach(task)

    def detach(self, *, finish: bool = False) -> None:
        """End this plan; the workers are kept for :meth:`prepare`.

        Args:
            finish: Let busy workers finish their job (its result is dropped)
                rather than end them now, so that they stay warm for the next
                plan. The worker for awaited jobs is ended if busy either way.
        """
        for worker in self._workers:
            if worker.in_flight and not (finish and worker.ahead):
                self._retire(worker)
        self._workers = [w for w in self._workers if w.alive]
        self._forget()

    def _attach(self, task: Task) -> None:
        if not task._initialized:
            task.init()
        self.task = task
        stages = list(task.root.iter_stages())
        self._index = {id(s): i for i, s in enumerate(stages)}
        self._safe = [s for s in stages if s.parallel_safe]
        self._layout = layout(stages)
        task.executor = self

    def _fork(self, *, ahead: bool, tree: bool = True) -> None:
        """Start one worker, a copy of this process.

        It has the attached tree, or (``tree`` False) none until a plan message
        brings the seed to compile one.
        """
        context = multiprocessing.get_context("fork")
        ours, theirs = context.Pipe(duplex=True)
        process = context.Process(
            target=serve,
            args=(
                theirs,
                self.task if tree else None,
                self.robot if tree else None,
                [w.conn for w in self._workers],
                AHEAD_NICENESS if ahead else 0,
                self.recompile,
            ),
            daemon=True,
            name="taskc-worker",
        )
        process.start()
        theirs.close()
        worker = _Worker(process, ours, ahead=ahead)
        if not ahead:
            self._workers.insert(0, worker)  # the awaited-job worker comes first
        else:
            self._workers.append(worker)

    def _retire(self, worker: _Worker) -> None:
        """End one worker now; a job it had is computed here when the search reaches it."""
        rss = _peak_rss(worker.process.pid)
        if rss is not None:
            self.worker_peak_rss.append(rss)
        if worker.process.is_alive():
            worker.process.terminate()
        self._end(worker)

    def _end(self, worker: _Worker) -> None:
        worker.process.join(timeout=5)
        if worker.process.is_alive():
            worker.process.kill()
            worker.process.join(timeout=5)
        worker.conn.close()
        self._lost(worker)

    def close(self) -> None:
        """End the workers now (work in progress is dropped) and detach from the task."""
        workers, self._workers = self._workers, []
        self.worker_peak_rss = [
            rss for w in workers if (rss := _peak_rss(w.process.pid)) is not None
        ]
        for worker in workers:
            if worker.process.is_alive():
                worker.process.terminate()
        for worker in workers:
            self._end(worker)
        self._forget()

    def _forget(self) -> None:
        """Detach from the task and drop the bookkeeping of its search."""
        if self.task is not None and self.task.executor is self:
            self.task.executor = None
        self.jobs_wasted += sum(1 for p in self._pending.values() if p.reply is not None)
        self._pending.clear()
        self._handed_out.clear()
        self._by_id.clear()
        self._urgent.clear()
        self._consumed.clear()

    @property
    def jobs_outstanding(self) -> int:
        """Jobs handed to workers (or computed by them) that the search has not used yet."""
        return len(self._pending)

    @property
    def worker_pids(self) -> list[int]:
        """Process ids of the live workers (the one for awaited jobs first)."""
        return [w.process.pid for w in self._workers if w.alive and w.process.pid is not None]

    # ---------------------------------------------------------- Executor protocol
    def begin(self, deadline: float | None, max_solutions: int) -> None:
        """A planning run starts with this deadline (``time.perf_counter`` value) or none.

        Once the task has ``max_solutions`` solutions (0: exhaustive), the run is
        over after the scheduler's current step, so nothing more is guessed.
        """
        self._deadline = deadline
        self._enough = max_solutions

    def end(self) -> None:
        """The planning run is over; workers keep their results for a resumed run."""
        self._deadline = None
        self._enough = 0

    def prefetch(self) -> None:
        """Hand the best upcoming jobs to idle workers."""
        self._collect(block=False)
        self._fill()

    def run(self, stage: Stage, job: Job) -> None:
        """Apply ``job``'s result to ``stage``: a worker's, or one computed here.

        A job no worker has yet goes to the next free worker, ahead of every
        job computed in advance; the scheduler waits for it (feeding the other
        workers meanwhile) rather than compute it itself, so that no worker idles
        while this process is busy. Only when no worker is left does it compute
        here.
        """
        key = job.key(stage)
        pending = self._pending.get(key)
        if pending is None:
            if not any(w.alive for w in self._workers):
                self._consumed[key] = job
                self.jobs_local += 1
                stage.execute_job(job)
                return
            pending = _Pending(stage, job, None)
            self._add(key, pending)
            self._urgent.append((key, pending))
            self._fill()
        while pending.reply is None and not pending.failed:
            if pending.worker is None and not any(w.alive for w in self._workers):
                pending.failed = True
                break
            self._check_stop()
            self._collect(block=True)
            self._fill()
        del self._pending[key]
        self._handed_out[id(stage)] -= 1
        self._consumed[key] = job
        if pending.failed or pending.reply is None:
            self.jobs_local += 1
            stage.execute_job(job)
            return
        sent = load_reply(pending.reply, job.states, stage, self.robot)
        self.jobs_remote += 1
        replay(stage, sent)

    # ----------------------------------------------------------------- internals
    def _check_stop(self) -> None:
        if self.task is not None and self.task.preempt_requested:
            raise Preempted
        if self._deadline is not None and time.perf_counter() >= self._deadline:
            raise Preempted

    def _add(self, key: Any, pending: _Pending) -> None:
        self._pending[key] = pending
        self._handed_out[id(pending.stage)] += 1

    def _least_busy(self, *, awaited: bool = False) -> _Worker | None:
        """The live worker with the fewest jobs, if it can take one more.

        Args:
            awaited: For a job the scheduler waits for: the worker for those if it
                is free, else any. Otherwise only the workers computing ahead.
        """
        free = [w for w in self._workers if w.alive and len(w.in_flight) < _DEPTH]
        if awaited:
            first = [w for w in free if not w.ahead]
            free = first or free
        else:
            free = [w for w in free if w.ahead]
        return min(free, key=lambda w: len(w.in_flight)) if free else None

    def _submit(self, worker: _Worker, pending: _Pending, key: Any) -> bool:
        """Send ``pending``'s job to ``worker``; False if it must wait for an idle worker.

        On a failure to send, the job is marked to be computed here (and True returned).
        """
        job_id = self._next_id
        job, stage = pending.job, pending.stage
        inputs = tuple((s.scene, s.properties) for s in job.states)
        message = (job_id, self._index[id(stage)], job.kind, inputs, job.extra)
        known = set(worker.known)
        try:
            data = dump_job(message, self._tokens, known)
        except Exception:  # unpicklable input: compute it here
            pending.failed = True
            return True
        if worker.in_flight and len(data) > _QUEUED_BYTES:
            return False
        self._next_id += 1
        pending.worker = worker
        try:
            worker.conn.send_bytes(job_id.to_bytes(8, "little", signed=True) + data)
        except Exception:  # a dead worker: compute it here
            pending.failed = True
            if not worker.process.is_alive():
                worker.alive = False
            return True
        worker.known = known
        worker.in_flight.append(job_id)
        self._by_id[job_id] = (key, pending)
        return True

    def _fill(self) -> None:
        """Top up the workers: first the jobs the scheduler waits for, then upcoming ones."""
        while self._urgent:
            worker = self._least_busy(awaited=True)
            if worker is None:
                return
            key, pending = self._urgent[0]
            if not self._submit(worker, pending, key):
                return  # too large to queue: it waits for an idle worker
            self._urgent.pop(0)
        if self._enough and self.task is not None and self.task.num_solutions >= self._enough:
            return  # the run ends with the scheduler's current step: a guess would go unused
        worker = self._least_busy()
        if worker is None:
            return
        slots = sum(_DEPTH - len(w.in_flight) for w in self._workers if w.alive and w.ahead)
        for stage, job in self._upcoming(slots):
            key = job.key(stage)
            if key in self._pending or key in self._consumed:
                continue
            pending = _Pending(stage, job, None)
            if not self._submit(worker, pending, key):
                return
            self._add(key, pending)
            worker = self._least_busy()
            if worker is None:
                return

    def _upcoming(self, slots: int) -> list[tuple[Stage, Job]]:
        """Upcoming jobs of the parallel-safe stages, in the order the scheduler may reach them.

        A serial container lets each child that can compute do one job per
        pass, in order; so the guess is every stage's next job in tree order,
        then every stage's second job, and so on. Of each stage, only as many as
        could be new for ``slots`` free places are looked at: its jobs already
        handed out come first in its list.
        """
        found: list[tuple[tuple[int, int], Stage, Job]] = []
        for order, stage in enumerate(self._safe):
            jobs = stage.upcoming_jobs(self._handed_out[id(stage)] + slots)
            found.extend(((rank, order), stage, job) for rank, job in enumerate(jobs))
        found.sort(key=lambda item: item[0])
        return [(stage, job) for _, stage, job in found]

    def _collect(self, *, block: bool) -> None:
        """Receive the replies that are there (``block``: wait up to one poll interval)."""
        busy = {w.conn: w for w in self._workers if w.alive and w.in_flight}
        if not busy:
            return
        for conn in wait(list(busy), timeout=_POLL_S if block else 0):
            worker = busy[conn]  # type: ignore[index]
            while worker.in_flight and worker.conn.poll(0):
                try:
                    job_id, status, payload = worker.conn.recv()
                except (EOFError, OSError):
                    self._lost(worker)
                    break
                worker.in_flight.remove(job_id)
                if job_id < 0:  # a worker's fresh tree: it must be the scheduler's
                    if job_id == worker.plan and (status != "ok" or payload != self._layout):
                        self._retire(worker)
                        break
                    continue  # or the answer to a plan announced before, never attached
                entry = self._by_id.pop(job_id, None)
                if entry is None:
                    continue
                _key, pending = entry
                if status == "ok":
                    pending.reply = payload
                else:
                    pending.failed = True

    def _lost(self, worker: _Worker) -> None:
        """A worker died: its job is computed here when the search reaches it."""
        worker.alive = False
        for job_id in worker.in_flight:
            entry = self._by_id.pop(job_id, None)
            if entry is not None:
                entry[1].failed = True
        worker.in_flight.clear()


def _peak_rss(pid: int | None) -> int | None:
    """A live process's peak resident memory in bytes (``VmHWM``), or None."""
    try:
        with open(f"/proc/{pid}/status", encoding="ascii") as status:
            for line in status:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError):
        return None
    return None
