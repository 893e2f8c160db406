"""Stage jobs: one unit of a stage's work as a pure function of its inputs, for executors.

A *job* is what one ``compute`` of a primitive stage processes: a propagator's
input state, a connecting stage's pair of states, an IK wrapper's target. A
stage whose jobs are pure — the result depends only on the stage's
configuration, the job's states and the task's seed (``problem_rng``), never
on earlier jobs — declares ``parallel_safe = True``. An :class:`Executor`
attached to the task may then compute such jobs ahead of time in other
processes; the scheduler still runs in one process, in MTC's order, and
applies each job's result at the moment it would have computed the job
itself. So a search gives the same solutions with any number of workers.

A job's result is what the stage *sent*: while a job runs under
:func:`capturing`, ``Stage._send`` and ``silent_failure`` record their calls
instead of touching the tree; :func:`replay` performs the recorded calls on
the real stage.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Protocol

if TYPE_CHECKING:
    from taskc.core.solution import Solution
    from taskc.core.stage import Stage
    from taskc.core.state import InterfaceState

__all__ = ["Executor", "Job", "Sent", "capturing", "replay"]


@dataclass(frozen=True, eq=False)
class Job:
    """One unit of a stage's work.

    Attributes:
        kind: What the stage does with the inputs: ``"forward"``, ``"backward"``,
            ``"pair"`` (connect), ``"ik"`` (solve one target), ...
        states: The input states, in the order the stage reads them.
        extra: Plain values the stage needs besides the states (picklable).
        token: The object that identifies the job in the scheduler (a state, a
            pending pair's first state, an upstream solution): two jobs of one
            stage with the same kind and token are the same job.
    """

    kind: str
    states: tuple[InterfaceState, ...]
    extra: tuple[Any, ...] = ()
    token: object = None

    def key(self, stage: Stage) -> tuple[int, str, tuple[int, ...]]:
        """Identity of the job within one planning run (objects are kept alive by the job)."""
        ids = tuple(id(s) for s in self.states)
        if self.token is not None:
            ids = (id(self.token), *ids)
        return (id(stage), self.kind, ids)


@dataclass
class Sent:
    """The recorded output of one job: the stage's ``_send`` calls and silent failures.

    Attributes:
        sends: ``(solution, start, end, new_start, new_end)`` per ``_send`` call.
        silent_failures: Number of ``silent_failure`` calls.
        seconds: Wall-clock seconds the job took where it ran.
    """

    sends: list[tuple[Solution, InterfaceState, InterfaceState, bool, bool]] = field(
        default_factory=list
    )
    silent_failures: int = 0
    seconds: float = 0.0


class Executor(Protocol):
    """Runs a parallel-safe stage's jobs, possibly ahead of time in other processes."""

    def begin(self, deadline: float | None, max_solutions: int) -> None:
        """A planning run starts; ``deadline`` is a ``time.perf_counter`` value or None.

        The run ends once the task has ``max_solutions`` solutions (0: exhaustive).
        """

    def prefetch(self) -> None:
        """Hand upcoming jobs to idle workers (called between scheduler iterations)."""

    def run(self, stage: Stage, job: Job) -> None:
        """Apply ``job``'s result to ``stage`` now (computing it if nobody has).

        Raises:
            Preempted: The task was asked to stop, or its deadline passed, while
                waiting for the result.
        """

    def end(self) -> None:
        """The planning run is over: drop outstanding work."""


@contextmanager
def capturing(stage: Stage) -> Iterator[Sent]:
    """Record ``stage``'s sends instead of performing them, for the ``with`` block."""
    sent = Sent()
    previous = stage._capture
    stage._capture = sent
    try:
        yield sent
    finally:
        stage._capture = previous


def replay(stage: Stage, sent: Sent) -> None:
    """Perform the recorded sends on ``stage`` (the states must be this process's)."""
    for solution, start, end, new_start, new_end in sent.sends:
        stage._send(solution, start, end, new_start=new_start, new_end=new_end)
    stage.num_failures += sent.silent_failures
