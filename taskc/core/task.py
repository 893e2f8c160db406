"""The task: the root container, initialization, the planning loop, preemption, seeds."""

from __future__ import annotations

import enum
import threading
import time
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np

from taskc.core.container import ContainerBase
from taskc.core.context import InitContext
from taskc.core.flags import GENERATE
from taskc.core.interface import Interface
from taskc.core.jobs import Executor
from taskc.core.report import StageStatistics, explain_failure, format_state, stage_statistics
from taskc.core.seeding import derive_rng
from taskc.core.serial import SerialContainer
from taskc.core.solution import Solution
from taskc.core.stage import Preempted, Stage

__all__ = ["PlanStatus", "Task", "TaskCallback"]

TaskCallback = Callable[["Task"], None]
"""Called after every planning iteration."""


class PlanStatus(enum.Enum):
    """Outcome of ``Task.plan``; true only for SUCCESS (at least one solution)."""

    SUCCESS = "success"
    FAILED = "failed"
    TIMED_OUT = "timed out"
    PREEMPTED = "preempted"

    def __bool__(self) -> bool:
        return self is PlanStatus.SUCCESS


class Task:
    """A planning task: a root container (serial by default) expected to be a generator.

    Args:
        name: The task's name, which is also the root container's name.
        stages: Initial children of the root.
        root: Use this container as the root instead of a new SerialContainer.
        seed: Seed of every random generator handed out by ``rng``.
        pruning: Enable pruning for the whole tree (containers inherit it).
        timeout: Default wall-clock budget of ``plan`` in seconds (None: unlimited).

    Attributes:
        root: The root container.
        seed: The task's seed.
        timeout: Default budget of ``plan`` (seconds), or None.
        planning_time: Seconds spent in the last ``plan`` call.
        cut_short: Whether the last ``plan`` call stopped at its timeout or a
            preempt rather than at ``max_solutions`` or the end of the search
            (its status is SUCCESS either way once a solution exists).
        executor: Computes the jobs of parallel-safe stages (e.g. in worker
            processes, :mod:`taskc.parallel`); None computes every job here, in
            the scheduler's order.
    """

    def __init__(
        self,
        name: str = "task",
        stages: Iterable[Stage] = (),
        *,
        root: ContainerBase | None = None,
        seed: int = 0,
        pruning: bool | None = None,
        timeout: float | None = None,
    ) -> None:
        self.root: ContainerBase = root if root is not None else SerialContainer(name)
        self.seed = int(seed)
        self.timeout = timeout
        for stage in stages:
            self.root.add(stage)
        if pruning is not None:
            self.pruning = pruning
        self.planning_time = 0.0
        self.cut_short = False
        self.executor: Executor | None = None
        self._preempt = threading.Event()
        self._initialized = False
        self._rngs: dict[str, np.random.Generator] = {}
        self._callbacks: list[TaskCallback] = []
        self.sink_backward = Interface(None, role="sink")
        self.sink_forward = Interface(None, role="sink")

    def __repr__(self) -> str:
        return f"Task({self.name!r}, {len(self.root)} stages)"

    # ------------------------------------------------------------- structure
    @property
    def name(self) -> str:
        """The task's (and root container's) name."""
        return self.root.name

    @property
    def properties(self) -> Any:
        """The root container's properties, inherited by stages that ask for them."""
        return self.root.properties

    def set_property(self, name: str, value: Any) -> None:
        """Set a property on the root container."""
        self.root.properties.set(name, value)

    @property
    def pruning(self) -> bool:
        """Whether failures prune partial solutions (inherited by every container)."""
        return bool(self.root.properties.get("pruning", False))

    @pruning.setter
    def pruning(self, value: bool) -> None:
        self.root.properties.set("pruning", bool(value))
        self._initialized = False

    def add(self, *stages: Stage) -> None:
        """Append stages to the root."""
        self.root.add(*stages)
        self._initialized = False

    def insert(self, stage: Stage, before: int = -1) -> None:
        """Insert a stage into the root (see ``ContainerBase.insert``)."""
        self.root.insert(stage, before)
        self._initialized = False

    def find_child(self, path: str) -> Stage | None:
        """The stage at ``path`` below the root (``"pick/approach"``), or None."""
        return self.root.find_child(path)

    def __getitem__(self, key: int | str) -> Stage:
        return self.root[key]

    def stages(self) -> list[Stage]:
        """Every stage, depth first, the root first."""
        return list(self.root.iter_stages())

    def rng(self, stage_path: str) -> np.random.Generator:
        """The random generator of ``stage_path``, derived from ``(seed, stage_path)``.

        The same generator object is returned until ``reset``, so a stage drawing
        repeatedly gets a continuing stream; after ``reset`` the stream restarts.
        """
        rng = self._rngs.get(stage_path)
        if rng is None:
            rng = self._rngs[stage_path] = derive_rng(self.seed, stage_path)
        return rng

    # ------------------------------------------------------------- lifecycle
    def reset(self) -> None:
        """Forget all solutions, states and statistics; the next plan starts afresh."""
        self.root.reset()
        self._rngs.clear()
        self._initialized = False

    def init(self) -> None:
        """Initialize the tree and resolve every interface.

        Raises:
            InitError: All errors of the tree, each with its stage path.
        """
        ctx = InitContext(self)
        self._rngs.clear()
        self.sink_backward = Interface(None, role="sink")
        self.sink_forward = Interface(None, role="sink")
        root = self.root
        root.init(ctx)
        root.prev_ends = self.sink_backward
        root.next_starts = self.sink_forward
        root.resolve_interface(GENERATE, ctx)
        self._initialized = not ctx.errors
        ctx.raise_if_errors()

    def add_task_callback(self, callback: TaskCallback) -> None:
        """Call ``callback(task)`` after every planning iteration."""
        self._callbacks.append(callback)

    # -------------------------------------------------------------- planning
    def plan(self, max_solutions: int = 0, timeout: float | None = None) -> PlanStatus:
        """Plan until ``max_solutions`` solutions (0: all), the timeout, or ``preempt()``.

        Initializes the tree first if needed; otherwise planning resumes where the
        previous call stopped (call ``reset`` to start afresh). The timeout is checked
        between iterations, so a long stage compute may overrun it.

        Args:
            max_solutions: Stop once the task has this many solutions (0: exhaustive).
            timeout: Wall-clock budget in seconds; None uses ``self.timeout``.

        Returns:
            SUCCESS if there is at least one solution, else FAILED, TIMED_OUT or
            PREEMPTED.

        Raises:
            InitError: The tree is invalid.
        """
        if not self._initialized:
            self.init()
        if timeout is None:
            timeout = self.timeout
        root = self.root
        t0 = time.perf_counter()
        outcome = PlanStatus.FAILED
        executor = self.executor
        if executor is not None:
            executor.begin(None if timeout is None else t0 + timeout, max_solutions)
        try:
            while root.can_compute() and (max_solutions <= 0 or root.num_solutions < max_solutions):
                if self._preempt.is_set():
                    outcome = PlanStatus.PREEMPTED
                    break
                if timeout is not None and time.perf_counter() - t0 >= timeout:
                    outcome = PlanStatus.TIMED_OUT
                    break
                if executor is not None:
                    executor.prefetch()
                try:
                    root.run_compute()
                except Preempted:  # stopped inside a step: a preempt, or the deadline
                    if self._preempt.is_set():
                        outcome = PlanStatus.PREEMPTED
                        break
                    if timeout is not None and time.perf_counter() - t0 >= timeout:
                        outcome = PlanStatus.TIMED_OUT
                        break
                    continue
                for callback in list(self._callbacks):
                    callback(self)
        finally:
            if executor is not None:
                executor.end()
            self._preempt.clear()
            self.planning_time = time.perf_counter() - t0
            self.cut_short = outcome is not PlanStatus.FAILED
        return PlanStatus.SUCCESS if root.num_solutions > 0 else outcome

    def preempt(self) -> None:
        """Ask a running (or the next) ``plan`` to stop; safe from another thread."""
        self._preempt.set()

    @property
    def preempt_requested(self) -> bool:
        """Whether ``preempt`` was called and ``plan`` has not returned since."""
        return self._preempt.is_set()

    # --------------------------------------------------------------- results
    @property
    def solutions(self) -> list[Solution]:
        """Full solutions, cheapest first (stable for equal costs)."""
        return self.root.solutions

    @property
    def num_solutions(self) -> int:
        """Number of full solutions."""
        return self.root.num_solutions

    @property
    def failures(self) -> list[Solution]:
        """The root's failed solutions."""
        return list(self.root.failures)

    def statistics(self) -> list[StageStatistics]:
        """Per-stage statistics, depth first."""
        return [stage_statistics(s) for s in self.root.iter_stages()]

    def print_state(self) -> str:
        """The per-stage report: flow, solutions, failures, time (returned, not printed)."""
        return format_state(self.root.iter_stages())

    def explain_failure(self) -> str:
        """The first stage without a solution that failed, and why (``""`` if none)."""
        return explain_failure(self.root.iter_stages())
