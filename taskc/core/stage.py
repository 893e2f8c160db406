"""The stage base class: properties, interfaces, solutions, and sending states on."""

from __future__ import annotations

import bisect
import time
from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from taskc.core.context import InitContext
from taskc.core.cost import CostFunction, CostTerm, as_cost_term
from taskc.core.flags import (
    UNKNOWN,
    InterfaceFlags,
    flow_symbols,
)
from taskc.core.interface import Interface
from taskc.core.jobs import Job, Sent
from taskc.core.properties import PropertyError, PropertyMap, undefined_error
from taskc.core.seeding import derive_rng, problem_rng
from taskc.core.solution import Solution, SubTrajectory
from taskc.core.state import InterfaceState

if TYPE_CHECKING:
    from taskc.core.container import ContainerBase
    from taskc.core.task import Task

__all__ = ["Preempted", "SolutionCallback", "Stage"]

SolutionCallback = Callable[[Solution], None]
"""Called with every successful solution of a stage."""


class Preempted(Exception):
    """Raised inside ``Task.plan`` to abort the current iteration after ``preempt()``."""


def _cost_key(solution: Solution) -> float:
    return solution.cost


class Stage:
    """Base of every stage: primitive stages, containers and wrappers.

    Args:
        name: The stage's name, unique among its siblings for path lookups.
        cost_term: A CostTerm, a callable on sub-trajectories, a constant, or None to
            keep the costs the stage computes.
        forward_properties: Names of state properties copied from an input state to
            the states this stage sends on.
        timeout: Seconds a single compute may take (stage-specific meaning), or None.

    Attributes:
        properties: The stage's typed properties.
        starts: Pull interface on the start side (stages that read their start).
        ends: Pull interface on the end side (stages that read their end).
        prev_ends: Where this stage pushes start states (the previous stage's ends).
        next_starts: Where this stage pushes end states (the next stage's starts).
        failures: Every failed solution, kept for introspection.
        num_failures: Failures counted, including silent ones.
        compute_time: Seconds spent in ``compute`` (children included for containers).
        num_computes: Number of ``compute`` calls.
    """

    kind: ClassVar[str] = "stage"
    parallel_safe: ClassVar[bool] = False
    """Whether the stage's jobs are pure functions of their inputs (see :mod:`taskc.core.jobs`).

    Only then may an executor compute them ahead of time in another process. A
    stage that says so draws random numbers only from ``problem_rng`` and keeps
    no state from one job to the next.
    """

    def __init__(
        self,
        name: str,
        *,
        cost_term: CostTerm | CostFunction | float | None = None,
        forward_properties: Iterable[str] = (),
        timeout: float | None = None,
    ) -> None:
        self.name = name
        self.parent: ContainerBase | None = None
        self.properties = PropertyMap()
        self.properties.declare(
            "timeout", (float, int), description="Seconds one compute of this stage may take."
        )
        if timeout is not None:
            self.properties.set("timeout", timeout)
        self.cost_term: CostTerm | None = as_cost_term(cost_term)
        self.forward_properties: list[str] = list(forward_properties)
        self.starts: Interface | None = None
        self.ends: Interface | None = None
        self.prev_ends: Interface | None = None
        self.next_starts: Interface | None = None
        self._solutions: list[Solution] = []
        self.failures: list[Solution] = []
        self.num_failures = 0
        self.compute_time = 0.0
        self.num_computes = 0
        self._callbacks: list[SolutionCallback] = []
        self._task: Task | None = None
        self._capture: Sent | None = None

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.name!r})"

    # ----------------------------------------------------------------- identity
    @property
    def path(self) -> str:
        """Names from the root down to this stage, joined by ``/`` (root included)."""
        names = [self.name]
        stage = self.parent
        while stage is not None:
            names.append(stage.name)
            stage = stage.parent
        return "/".join(reversed(names))

    @property
    def relative_path(self) -> str:
        """The path below the root (``""`` for the root itself)."""
        return self.path.partition("/")[2] if self.parent is not None else ""

    @property
    def depth(self) -> int:
        """Number of ancestors."""
        n, stage = 0, self.parent
        while stage is not None:
            n, stage = n + 1, stage.parent
        return n

    @property
    def task(self) -> Task | None:
        """The task this stage was initialized in, if any."""
        return self._task

    @property
    def rng(self) -> np.random.Generator:
        """This stage's random generator, derived from the task seed and the stage path."""
        if self._task is not None:
            return self._task.rng(self.path)
        return derive_rng(0, self.path)

    def problem_rng(self, *parts: object) -> np.random.Generator:
        """A fresh generator for one planning problem: the task seed and ``parts`` only.

        See :func:`taskc.core.seeding.problem_rng`: the same problem (e.g. a
        start and a goal state) gets the same numbers whatever the stage is
        called and whenever the search reaches it.
        """
        return problem_rng(self._task.seed if self._task is not None else 0, *parts)

    # -------------------------------------------------------------- properties
    def property_chain(self, *, anonymous: bool = False) -> list[tuple[str, PropertyMap]]:
        """``(path, properties)`` of this stage and each ancestor up to the root.

        With ``anonymous`` this stage's path is left empty, for messages that get
        the path prefixed anyway (init errors).
        """
        chain: list[tuple[str, PropertyMap]] = []
        stage: Stage | None = self
        while stage is not None:
            chain.append((stage.path, stage.properties))
            stage = stage.parent
        if anonymous:
            chain[0] = ("", self.properties)
        return chain

    def require(self, name: str, *, anonymous: bool = False) -> Any:
        """The value of property ``name``.

        Args:
            name: The property.
            anonymous: Leave this stage's path out of the message (see
                ``property_chain``).

        Raises:
            PropertyError: It has no value; the message walks up the tree saying
                where the value was expected to come from.
        """
        if name in self.properties:
            prop = self.properties.property(name)
            if prop.is_defined():
                return prop.value
        raise undefined_error(name, self.property_chain(anonymous=anonymous))

    # --------------------------------------------------------------- solutions
    @property
    def solutions(self) -> list[Solution]:
        """Successful solutions, cheapest first (stable for equal costs)."""
        return list(self._solutions)

    @property
    def num_solutions(self) -> int:
        """Number of successful solutions."""
        return len(self._solutions)

    def set_cost_term(self, term: CostTerm | CostFunction | float | None) -> None:
        """Replace the cost term (None restores the default: keep the computed cost)."""
        self.cost_term = as_cost_term(term)

    def add_solution_callback(self, callback: SolutionCallback) -> SolutionCallback:
        """Call ``callback`` with every future successful solution; returns it."""
        self._callbacks.append(callback)
        return callback

    def remove_solution_callback(self, callback: SolutionCallback) -> None:
        """Stop calling ``callback``."""
        self._callbacks = [c for c in self._callbacks if c is not callback]

    # -------------------------------------------------------------- interfaces
    def required_interface(self) -> InterfaceFlags:
        """The interface this stage needs (UNKNOWN while unresolved)."""
        return UNKNOWN

    def interface_flags(self) -> InterfaceFlags:
        """The interface actually wired: which pull and push interfaces exist."""
        flags = UNKNOWN
        if self.starts is not None:
            flags |= InterfaceFlags.READS_START
        if self.ends is not None:
            flags |= InterfaceFlags.READS_END
        if self.prev_ends is not None:
            flags |= InterfaceFlags.WRITES_PREV_END
        if self.next_starts is not None:
            flags |= InterfaceFlags.WRITES_NEXT_START
        return flags

    @property
    def flow(self) -> str:
        """Flow symbols of the required interface, e.g. ``"→ →"``."""
        return flow_symbols(self.required_interface())

    # -------------------------------------------------------------- lifecycle
    def reset(self) -> None:
        """Forget solutions, failures, states, statistics and derived property values."""
        self.starts = self.ends = self.prev_ends = self.next_starts = None
        self._solutions = []
        self.failures = []
        self.num_failures = 0
        self.compute_time = 0.0
        self.num_computes = 0
        self.properties.reset()

    def init(self, ctx: InitContext) -> None:
        """Prepare for planning: reset, then inherit properties from the parent.

        Subclasses extend this with their own checks, reporting through ``ctx.error``.
        """
        self.reset()
        self._task = ctx.task
        if self.parent is not None:
            try:
                self.properties.perform_init_from("parent", self.parent.properties)
            except PropertyError as exc:
                ctx.error(self, exc.message)

    def resolve_interface(self, expected: InterfaceFlags, ctx: InitContext) -> None:
        """Adapt to the interface the container expects (a no-op for fixed interfaces)."""

    def can_compute(self) -> bool:
        """Whether ``compute`` has work to do."""
        return False

    def has_pending_partner(self, state: InterfaceState, *, start_side: bool) -> bool:
        """Whether ``state`` still waits in a pending pair (Connecting stages only)."""
        return False

    def compute(self) -> None:
        """Do one unit of work (override)."""

    def run_compute(self) -> None:
        """``compute`` with preemption check and time accounting.

        Raises:
            Preempted: The task was asked to stop.
        """
        task = self._task
        if task is not None and task.preempt_requested:
            raise Preempted
        t0 = time.perf_counter()
        self.num_computes += 1
        try:
            self.compute()
        finally:
            self.compute_time += time.perf_counter() - t0

    # ------------------------------------------------------------------- jobs
    def upcoming_jobs(self, limit: int | None = None) -> list[Job]:
        """The jobs later ``compute`` calls will process, best first (parallel-safe stages).

        Args:
            limit: At most this many (the first ones); None: all.
        """
        return []

    def execute_job(self, job: Job) -> None:
        """Do ``job``'s work and send the results (parallel-safe stages override)."""
        raise NotImplementedError(f"{type(self).__name__} has no jobs")

    def run_job(self, job: Job) -> None:
        """Do ``job`` here, or apply the result the task's executor computed for it."""
        task = self._task
        executor = task.executor if task is not None else None
        if executor is None or not self.parallel_safe:
            self.execute_job(job)
        else:
            executor.run(self, job)

    # ------------------------------------------------------- sending solutions
    def spawn(self, state: InterfaceState, solution: Solution | float = 0.0) -> None:
        """Generator output: the state goes to both sides, joined by ``solution``.

        Args:
            state: A template; copies are pushed to the previous stage's ends and the
                next stage's starts.
            solution: The solution (usually a SubTrajectory) or just its cost.
        """
        self.spawn_pair(state.copy(), state.copy(), solution)

    def spawn_pair(
        self, start: InterfaceState, end: InterfaceState, solution: Solution | float = 0.0
    ) -> None:
        """Generator output with different start and end states (e.g. grasping)."""
        sol = _as_solution(solution)
        self._send(sol, start, end, new_start=True, new_end=True)

    def send_forward(
        self, start: InterfaceState, end: InterfaceState, solution: Solution | float = 0.0
    ) -> None:
        """Forward propagation: ``start`` was read from ``starts``; ``end`` is new."""
        self.copy_forwarded_properties(start, end)
        self._send(_as_solution(solution), start, end, new_start=False, new_end=True)

    def send_backward(
        self, start: InterfaceState, end: InterfaceState, solution: Solution | float = 0.0
    ) -> None:
        """Backward propagation: ``end`` was read from ``ends``; ``start`` is new."""
        self.copy_forwarded_properties(end, start)
        self._send(_as_solution(solution), start, end, new_start=True, new_end=False)

    def connect_states(
        self, start: InterfaceState, end: InterfaceState, solution: Solution | float = 0.0
    ) -> None:
        """Connecting output: both states exist already."""
        self._send(_as_solution(solution), start, end, new_start=False, new_end=False)

    def silent_failure(self) -> None:
        """Count a failure that stores nothing (no comment to show)."""
        if self._capture is not None:
            self._capture.silent_failures += 1
            return
        self.num_failures += 1

    def copy_forwarded_properties(self, source: InterfaceState, target: InterfaceState) -> None:
        """Copy the ``forward_properties`` of ``source`` into ``target`` (not overwriting).

        ``send_forward``/``send_backward`` do this; generators that derive states from
        an upstream state (e.g. an IK wrapper) call it themselves.
        """
        for name in self.forward_properties:
            if name in source.properties and name not in target.properties:
                target.properties[name] = source.properties[name]

    def apply_cost_term(self, solution: Solution) -> None:
        """Replace the cost of a (non-failed) solution by this stage's cost term."""
        if self.cost_term is None or solution.is_failure:
            return
        cost, comment = self.cost_term(solution)
        solution.cost = float(cost)
        solution.add_comment(comment)

    def _send(
        self,
        sol: Solution,
        start: InterfaceState,
        end: InterfaceState,
        *,
        new_start: bool,
        new_end: bool,
    ) -> None:
        if self._capture is not None:
            self._capture.sends.append((sol, start, end, new_start, new_end))
            return
        sol.creator = self
        sol.start = start
        sol.end = end
        self.apply_cost_term(sol)
        if not sol.is_failure:
            start.outgoing.append(sol)
            end.incoming.append(sol)
            if new_start and self.prev_ends is not None:
                start.initial_priority(sol.cost)
                self.prev_ends.add(start)
            if new_end and self.next_starts is not None:
                end.initial_priority(sol.cost)
                self.next_starts.add(end)
        self._new_solution(sol)

    def _new_solution(self, sol: Solution) -> None:
        """Store ``sol`` and tell the parent and the callbacks."""
        if sol.is_failure:
            self.num_failures += 1
            self.failures.append(sol)
            if self.parent is not None:
                self.parent.on_child_failure(self, sol)
            return
        bisect.insort_right(self._solutions, sol, key=_cost_key)
        for callback in list(self._callbacks):
            callback(sol)
        if self.parent is not None:
            self.parent.on_child_solution(self, sol)


def _as_solution(solution: Solution | float) -> Solution:
    if isinstance(solution, Solution):
        return solution
    return SubTrajectory(cost=float(solution))
