"""MTC-style mockup stages with scripted costs, for tests of the task engine."""

from __future__ import annotations

import itertools
import time
from collections import defaultdict
from collections.abc import Iterable
from typing import Any

from taskc.core.connecting import Connecting
from taskc.core.flags import Direction
from taskc.core.generator import Generator, MonitoringGenerator
from taskc.core.parallel import Wrapper
from taskc.core.propagating import PropagatingEitherWay
from taskc.core.solution import Solution, SubTrajectory
from taskc.core.stage import Stage
from taskc.core.state import InterfaceState
from taskc.testing.costs import CostsLike, PredefinedCosts, as_costs

__all__ = [
    "BackwardMockup",
    "ConnectMockup",
    "DelayingWrapper",
    "ForwardMockup",
    "GeneratorMockup",
    "MonitoringGeneratorMockup",
    "PropagatorMockup",
    "TimedForwardMockup",
    "reset_mockup_ids",
]

_counters: defaultdict[str, itertools.count[int]] = defaultdict(lambda: itertools.count(1))


def reset_mockup_ids() -> None:
    """Restart the automatic names (GEN1, CON1, PRO1, FWD1, BWD1, MON1, DEL1)."""
    _counters.clear()


def _auto_name(prefix: str, name: str | None) -> str:
    return name if name is not None else f"{prefix}{next(_counters[prefix])}"


def _sub_trajectory(cost: float, trajectory: Any, comment: str = "") -> SubTrajectory:
    sol = SubTrajectory(trajectory, cost, comment)
    if sol.is_failure and not comment:
        sol.comment = "scripted failure"
    return sol


class GeneratorMockup(Generator):
    """Spawns states with scripted costs until the cost list is exhausted.

    Args:
        costs: Costs of the spawned states (default: one state of cost 0).
        solutions_per_compute: States spawned per compute.
        name: Default ``GEN<n>``.
        scene: The scene of every spawned state.
        trajectory: Attached to every solution.
        **kwargs: Passed on to ``Stage`` (e.g. ``cost_term``).

    Attributes:
        runs: Number of computes.
    """

    def __init__(
        self,
        costs: CostsLike = (0.0,),
        solutions_per_compute: int = 1,
        name: str | None = None,
        scene: Any = None,
        trajectory: Any = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(_auto_name("GEN", name), **kwargs)
        self.costs: PredefinedCosts = as_costs(costs)
        self.solutions_per_compute = solutions_per_compute
        self.scene = scene
        self.trajectory = trajectory
        self.runs = 0

    def can_compute(self) -> bool:
        """Until the costs are exhausted."""
        return not self.costs.exhausted()

    def compute(self) -> None:
        """Spawn the next states."""
        self.runs += 1
        for _ in range(self.solutions_per_compute):
            if self.costs.exhausted():
                break
            self.spawn(
                InterfaceState(self.scene), _sub_trajectory(self.costs.cost(), self.trajectory)
            )


class MonitoringGeneratorMockup(MonitoringGenerator):
    """Spawns one state (the monitored solution's end scene) per monitored solution."""

    def __init__(
        self,
        monitored: Stage | str | None = None,
        costs: CostsLike = 0.0,
        name: str | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(_auto_name("MON", name), monitored, **kwargs)
        self.costs: PredefinedCosts = as_costs(costs)
        self.runs = 0

    def on_new_solution(self, solution: Solution) -> None:
        """Spawn a state with the monitored end scene."""
        if self.costs.exhausted():
            return
        self.runs += 1
        scene = solution.end.scene if solution.end is not None else None
        self.spawn(InterfaceState(scene), _sub_trajectory(self.costs.cost(), None))


class ConnectMockup(Connecting):
    """Connects every pair with the next scripted cost (default: constant 0).

    The comment of each solution is ``"<start cost> -> <end cost>"`` (the states'
    priority costs).
    """

    def __init__(
        self,
        costs: CostsLike = 0.0,
        name: str | None = None,
        trajectory: Any = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(_auto_name("CON", name), **kwargs)
        self.costs: PredefinedCosts = as_costs(costs)
        self.trajectory = trajectory
        self.runs = 0

    def can_compute(self) -> bool:
        """A pending enabled pair and costs left."""
        return not self.costs.exhausted() and super().can_compute()

    def compute_pair(self, start: InterfaceState, end: InterfaceState) -> None:
        """Connect with the next cost."""
        self.runs += 1
        comment = f"{start.priority.cost:g} -> {end.priority.cost:g}"
        cost = self.costs.cost()
        self.connect_states(start, end, _sub_trajectory(cost, self.trajectory, comment))


class PropagatorMockup(PropagatingEitherWay):
    """Propagates each input state with scripted costs (default: constant 0).

    Args:
        costs: Costs of the solutions.
        solutions_per_compute: Solutions per input state (0: silent exhaustion).
        name: Default ``PRO<n>`` (``FWD<n>``/``BWD<n>`` for the fixed subclasses).
        direction: None (resolved from the neighbours), FORWARD or BACKWARD.
        trajectory: Attached to every solution.
        **kwargs: Passed on to ``Stage``.
    """

    prefix = "PRO"

    def __init__(
        self,
        costs: CostsLike = 0.0,
        solutions_per_compute: int = 1,
        name: str | None = None,
        direction: Direction | None = None,
        trajectory: Any = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(_auto_name(self.prefix, name), direction, **kwargs)
        self.costs: PredefinedCosts = as_costs(costs)
        self.solutions_per_compute = solutions_per_compute
        self.trajectory = trajectory
        self.runs = 0

    def can_compute(self) -> bool:
        """An enabled input state and costs left."""
        return not self.costs.exhausted() and super().can_compute()

    def _costs(self) -> Iterable[float]:
        for _ in range(self.solutions_per_compute):
            if self.costs.exhausted():
                return
            yield self.costs.cost()

    def compute_forward(self, start: InterfaceState) -> None:
        """Send new end states."""
        self.runs += 1
        for cost in self._costs():
            end = InterfaceState(start.scene)
            self.send_forward(start, end, _sub_trajectory(cost, self.trajectory))

    def compute_backward(self, end: InterfaceState) -> None:
        """Send new start states."""
        self.runs += 1
        for cost in self._costs():
            start = InterfaceState(end.scene)
            self.send_backward(start, end, _sub_trajectory(cost, self.trajectory))


class ForwardMockup(PropagatorMockup):
    """A forward-only PropagatorMockup (``FWD<n>``)."""

    prefix = "FWD"

    def __init__(
        self, costs: CostsLike = 0.0, solutions_per_compute: int = 1, **kwargs: Any
    ) -> None:
        super().__init__(costs, solutions_per_compute, direction=Direction.FORWARD, **kwargs)


class BackwardMockup(PropagatorMockup):
    """A backward-only PropagatorMockup (``BWD<n>``)."""

    prefix = "BWD"

    def __init__(
        self, costs: CostsLike = 0.0, solutions_per_compute: int = 1, **kwargs: Any
    ) -> None:
        super().__init__(costs, solutions_per_compute, direction=Direction.BACKWARD, **kwargs)


class TimedForwardMockup(ForwardMockup):
    """A ForwardMockup that sleeps ``delay`` seconds per compute (default 10 ms)."""

    def __init__(self, delay: float = 0.01, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.delay = delay

    def compute_forward(self, start: InterfaceState) -> None:
        """Sleep, then propagate."""
        time.sleep(self.delay)
        super().compute_forward(start)


class DelayingWrapper(Wrapper):
    """Skips computes of its child: before each child compute, wait that many computes.

    ``delays=[1, 0, 2]``: skip one compute, compute, compute, skip two, compute; an
    empty list means no more delays.
    """

    def __init__(
        self,
        delays: Iterable[int],
        stage: Stage | None = None,
        name: str | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(_auto_name("DEL", name), stage, **kwargs)
        self.delays = list(delays)
        self._initial = list(self.delays)
        self.runs = 0

    def reset(self) -> None:
        """Restart the delays."""
        super().reset()
        self.delays = list(self._initial)

    def compute(self) -> None:
        """Skip while the front delay is positive, else compute the child."""
        self.runs += 1
        if self.delays:
            if self.delays[0] > 0:
                self.delays[0] -= 1
                return
            self.delays.pop(0)
        super().compute()
