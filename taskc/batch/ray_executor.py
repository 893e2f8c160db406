"""The Ray executor: one Ray actor per worker, on this machine (``auto``) or a cluster.

Each actor is a worker process that loads the task's robot once and plans one
job at a time; it returns the row and the files' bytes, and the driver writes
them, so workers on other machines need no shared output directory (they do
need taskc, the task file and its robot config at the same paths). A failed
attempt (an exception, a dead actor, or one past its time limit, killed with
``ray.kill``) costs a fresh actor. Ray is an optional extra:
``pip install 'taskc[ray]'``.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from typing import Any

from taskc.batch.executor import Executor, OnStart
from taskc.batch.jobs import Attempt, Job
from taskc.errors import TaskcError


class _Planner:
    """The actor's class: a worker process that plans jobs (wrapped by ``ray.remote``)."""

    def __init__(self, task: str) -> None:
        import signal

        signal.signal(signal.SIGINT, signal.SIG_IGN)
        from taskc.batch.variant import preload

        preload(task)

    def where(self) -> dict[str, Any]:
        """``{host, pid}`` of this actor."""
        import os
        import socket

        return {"host": socket.gethostname(), "pid": os.getpid()}

    def plan(self, job: Job) -> Attempt:
        """Plan ``job``; see :func:`taskc.batch.jobs.run_job`."""
        from taskc.batch.jobs import run_job

        return run_job(job)


@dataclass
class _Slot:
    actor: Any
    where: Any  # the ObjectRef of its where() call, then the dict
    job: Job | None = None
    ref: Any = None
    deadline: float | None = None


class RayExecutor(Executor):
    """Ray actors as workers (see the module docstring).

    Args:
        workers: Actors to start (default: the cluster's CPUs).
        limit_s: Wall-clock seconds an attempt may take.
        on_start: Called when an actor starts a job.
        address: ``"auto"`` starts a local Ray instance; anything else is the
            address of a running cluster to join (``ray://host:10001`` or ``host:6379``).
    """

    name = "ray"

    def __init__(
        self, workers: int | None, limit_s: float | None, on_start: OnStart | None, *, address: str
    ) -> None:
        super().__init__(workers or 0, limit_s, on_start)
        self.address = address

    def start(self, task: str) -> None:
        """Connect to (or start) Ray and start the actors."""
        try:
            import ray
        except ImportError:
            raise TaskcError(
                "--ray needs Ray, an optional extra: pip install 'taskc[ray]'"
            ) from None
        self.ray = ray
        self.task = task
        self.owns_ray = not ray.is_initialized()
        if self.owns_ray:
            try:
                if self.address == "auto":
                    ray.init(
                        num_cpus=self.workers or None,
                        include_dashboard=False,
                        logging_level=logging.ERROR,
                        log_to_driver=False,
                    )
                else:
                    ray.init(address=self.address, logging_level=logging.ERROR, log_to_driver=False)
            except Exception as exc:  # Ray's own errors: name the address and the cause
                raise TaskcError(f"cannot start or join Ray at '{self.address}': {exc}") from None
        if not self.workers:
            self.workers = max(1, int(ray.cluster_resources().get("CPU", 1)))
        self.remote: Any = ray.remote(num_cpus=1, max_restarts=0, max_task_retries=0)(_Planner)
        self.slots = [self._spawn() for _ in range(self.workers)]

    def _spawn(self) -> _Slot:
        actor = self.remote.remote(self.task)
        return _Slot(actor, actor.where.remote())

    def idle(self) -> int:
        """Actors without a job."""
        return sum(1 for s in self.slots if s.job is None)

    def submit(self, job: Job) -> None:
        """Give ``job`` to an idle actor."""
        slot = next(s for s in self.slots if s.job is None)
        slot.job, slot.ref = job, slot.actor.plan.remote(job)
        slot.deadline = time.monotonic() + self.limit_s if self.limit_s is not None else None
        if self.on_start is not None:
            self.on_start(job, self._where(slot))

    def _where(self, slot: _Slot) -> dict[str, Any]:
        if not isinstance(slot.where, dict):
            try:
                slot.where = self.ray.get(slot.where, timeout=60)
            except Exception:
                slot.where = {}
        return dict(slot.where)

    def wait(self, timeout: float) -> list[Attempt]:
        """Attempts finished within ``timeout`` s; failed or overdue actors are replaced."""
        busy = [s for s in self.slots if s.job is not None]
        if not busy:
            time.sleep(min(timeout, 0.05))
            return []
        ready, _ = self.ray.wait([s.ref for s in busy], num_returns=len(busy), timeout=timeout)
        done: list[Attempt] = []
        now = time.monotonic()
        for slot in busy:
            job = slot.job
            assert job is not None
            if slot.ref in ready:
                done.append(self._collect(slot, job))
            elif slot.deadline is not None and now > slot.deadline:
                info = self._where(slot)
                self._replace(slot)
                done.append(Attempt(job, None, {}, self._killed_message(), info, self.limit_s or 0))
        return done

    def _collect(self, slot: _Slot, job: Job) -> Attempt:
        try:
            attempt: Attempt = self.ray.get(slot.ref)
        except self.ray.exceptions.RayActorError as exc:
            info = self._where(slot)
            self._replace(slot)
            cause = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            return Attempt(job, None, {}, f"its Ray worker died ({cause})", info, 0.0)
        except self.ray.exceptions.RayError as exc:
            info = self._where(slot)
            self._replace(slot)
            return Attempt(job, None, {}, f"raised in Ray: {type(exc).__name__}", info, 0.0)
        slot.job = slot.ref = slot.deadline = None
        if attempt.failure is not None:
            self._replace(slot)
        return attempt

    def _replace(self, slot: _Slot) -> None:
        self.ray.kill(slot.actor, no_restart=True)
        fresh = self._spawn()
        slot.actor, slot.where = fresh.actor, fresh.where
        slot.job = slot.ref = slot.deadline = None

    def close(self, *, now: bool = False) -> None:
        """Stop the actors (and the Ray instance this executor started)."""
        for slot in getattr(self, "slots", []):
            self.ray.kill(slot.actor, no_restart=True)
        self.slots = []
        if getattr(self, "owns_ray", False):
            self.ray.shutdown()
