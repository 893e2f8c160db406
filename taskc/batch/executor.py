"""What the batch runner needs from an executor: workers that take jobs and report attempts."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from typing import Any

from taskc.batch.jobs import Attempt, Job

OnStart = Callable[[Job, dict[str, Any]], None]
"""Called in the driver when a worker starts a job: the job and ``{host, pid}`` of the worker."""


class Executor(ABC):
    """A set of worker processes, each planning one job at a time.

    A worker that fails an attempt (planning raised, the process died, or it ran
    past ``limit_s``) is replaced by a fresh one; the runner decides about retries.

    Args:
        workers: How many jobs run at once.
        limit_s: Wall-clock seconds an attempt may take before its worker is killed
            (None: no limit).
        on_start: Called when a worker starts a job.
    """

    name = "executor"

    def __init__(self, workers: int, limit_s: float | None, on_start: OnStart | None) -> None:
        self.workers = workers
        self.limit_s = limit_s
        self.on_start = on_start

    @abstractmethod
    def start(self, task: str) -> None:
        """Start the workers; each loads ``task``'s robot once."""

    @abstractmethod
    def idle(self) -> int:
        """How many workers can take a job now."""

    @abstractmethod
    def submit(self, job: Job) -> None:
        """Give ``job`` to an idle worker."""

    @abstractmethod
    def wait(self, timeout: float) -> list[Attempt]:
        """The attempts finished (or failed) within ``timeout`` seconds."""

    @abstractmethod
    def close(self, *, now: bool = False) -> None:
        """Stop the workers: after their current job, or (``now``) at once, losing it."""

    def _killed_message(self) -> str:
        return (
            f"ran past its time limit of {self.limit_s:g} s (the planning timeout plus grace); "
            "its worker was killed"
        )


def died_message(exitcode: int | None) -> str:
    """Why a worker process ended, from its exit code (negative: the signal)."""
    import signal

    if exitcode is not None and exitcode < 0:
        try:
            name = signal.Signals(-exitcode).name
        except ValueError:
            name = f"signal {-exitcode}"
        return f"its worker process died ({name})"
    return f"its worker process died (exit code {exitcode})"
