"""Fallbacks: try children one after the other, moving on only when one finds nothing."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from taskc.core.connecting import Connecting
from taskc.core.container import mirror_priority
from taskc.core.context import InitContext
from taskc.core.flags import (
    CONNECT,
    GENERATE,
    PROPAGATE_BACKWARDS,
    PROPAGATE_FORWARDS,
    InterfaceFlags,
)
from taskc.core.interface import Interface, Update
from taskc.core.parallel import ParallelContainerBase
from taskc.core.solution import Solution, SubTrajectory, WrappedSolution
from taskc.core.stage import Stage
from taskc.core.state import InterfaceState

__all__ = ["Fallbacks"]


@dataclass
class _Job:
    """One external input state worked on by one child at a time."""

    external: InterfaceState
    internal: InterfaceState | None = None
    child: int = 0
    succeeded: bool = False
    last_comment: str = ""


class Fallbacks(ParallelContainerBase):
    """Children are alternatives tried in order; the first that succeeds is used.

    The behaviour depends on the resolved interface:

    * generator (``← →``): the current child runs until exhausted; if the container
      has any solution by then it stops, else it moves to the next child;
    * propagator (``→ →`` or ``← ←``): each external input state is a job given to
      the first child; a child exhausted on the job without a solution passes the job
      to the next child; every new job starts again with the first child;
    * connecting (``→ ←``, Connecting children only): states go to the first child;
      a pair that fails in one child is handed to the next; only the last child's
      failure counts as the container's.

    Children's failures never prune while a later child may still succeed.
    """

    kind = "fallbacks"
    shields_failures = True

    def __init__(self, name: str, stages: Iterable[Stage] = (), **kwargs: Any) -> None:
        super().__init__(name, stages, **kwargs)
        self._mode = "unknown"
        self._active = 0
        self._job: _Job | None = None

    @property
    def mode(self) -> str:
        """``"generator"``, ``"propagator"``, ``"connect"`` or ``"unknown"``."""
        return self._mode

    def reset(self) -> None:
        """Also forget the active child and job."""
        super().reset()
        self._mode = "unknown"
        self._active = 0
        self._job = None

    def resolve_interface(self, expected: InterfaceFlags, ctx: InitContext) -> None:
        """Resolve like any parallel container, then pick the mode."""
        super().resolve_interface(expected, ctx)
        if self._mode == "connect":
            for child in self._children:
                if not isinstance(child, Connecting):
                    ctx.error(
                        child,
                        "a connecting Fallbacks container accepts only connecting stages "
                        f"as children, not a {child.kind} ({child.flow})",
                    )

    def create_external_interfaces(self) -> None:
        """Choose the mode; copy states only where the mode needs it."""
        mine = self._required
        if mine == GENERATE:
            self._mode = "generator"
        elif mine in (PROPAGATE_FORWARDS, PROPAGATE_BACKWARDS):
            self._mode = "propagator"
            if mine == PROPAGATE_FORWARDS:
                self.starts = Interface(self, _mirror, role="starts")
            else:
                self.ends = Interface(self, _mirror, role="ends")
        elif mine == CONNECT:
            self._mode = "connect"
            first = self._children[0] if self._children else None
            if first is not None and first.starts is not None and first.ends is not None:
                self.starts = self.make_pull_interface("starts", [first.starts])
                self.ends = self.make_pull_interface("ends", [first.ends])
        else:
            self._mode = "unknown"

    # -------------------------------------------------------------- scheduling
    def can_compute(self) -> bool:
        """Whether the active child (per mode) has work."""
        if self._mode == "generator":
            return self._active_generator() is not None
        if self._mode == "propagator":
            return self._advance_job()
        return any(child.can_compute() for child in self._children)

    def compute(self) -> None:
        """Compute the active child once."""
        if self._mode == "generator":
            child = self._active_generator()
        elif self._mode == "propagator":
            job = self._job if self._advance_job() else None
            child = self._children[job.child] if job is not None else None
        else:
            child = next((c for c in self._children if c.can_compute()), None)
        if child is not None:
            child.run_compute()
        if self._mode == "propagator":
            self._close_finished_job()

    def _active_generator(self) -> Stage | None:
        while self._active < len(self._children):
            child = self._children[self._active]
            if child.can_compute():
                return child
            if self._solutions:
                return None
            self._active += 1
        return None

    def _advance_job(self) -> bool:
        forward = self._required == PROPAGATE_FORWARDS
        pull = self.starts if forward else self.ends
        while True:
            job = self._job
            if job is None:
                if pull is None or not pull.has_enabled_front():
                    return False
                job = _Job(pull.pop())
                self._job = job
                self._feed(job, forward)
            if self._children[job.child].can_compute():
                return True
            if not job.succeeded and job.child + 1 < len(self._children):
                job.child += 1
                self._feed(job, forward)
                continue
            if not job.succeeded:
                self._job_failed(job, forward)
            self._job = None

    def _close_finished_job(self) -> None:
        """End the job now if no child can do more on it (reporting a failure at once)."""
        job = self._job
        if job is None or self._children[job.child].can_compute():
            return
        if job.succeeded or job.child + 1 >= len(self._children):
            if not job.succeeded:
                self._job_failed(job, self._required == PROPAGATE_FORWARDS)
            self._job = None

    def _feed(self, job: _Job, forward: bool) -> None:
        child = self._children[job.child]
        target = child.starts if forward else child.ends
        if target is not None:
            job.internal = self.copy_into(job.external, target)

    def _job_failed(self, job: _Job, forward: bool) -> None:
        failure = SubTrajectory.failure(job.last_comment or "no fallback found a solution")
        other = job.external.copy()
        if forward:
            self.lift_solution(failure, job.internal, other)
        else:
            self.lift_solution(failure, other, job.internal)

    # ------------------------------------------------------- child callbacks
    def on_child_solution(self, child: Stage, solution: Solution) -> None:
        """Lift the solution; mark the current job as done."""
        job = self._job
        if self._mode == "propagator" and job is not None:
            job.succeeded = True
        super().on_child_solution(child, solution)

    def on_child_failure(self, child: Stage, solution: Solution) -> None:
        """Hand a failed pair to the next child (connect mode); never prune early."""
        if self._mode == "propagator" and self._job is not None:
            self._job.last_comment = solution.comment
        if self._mode != "connect":
            return
        index = self._children.index(child)
        if index + 1 < len(self._children):
            nxt = self._children[index + 1]
            if isinstance(nxt, Connecting) and solution.start and solution.end:
                nxt.add_pending_pair(solution.start, solution.end)
            return
        self.lift_solution(WrappedSolution(solution), solution.start, solution.end)


def _mirror(state: InterfaceState, update: Update) -> None:
    """Fallbacks copy states into children on demand; only mirror priority changes."""
    if update & Update.PRIORITY:
        mirror_priority(state)
