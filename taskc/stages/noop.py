"""NoOp: passes the state through unchanged, with an empty solution (MTC NoOp)."""

from __future__ import annotations

from typing import Any

from taskc.core.cost import CostFunction, CostTerm
from taskc.core.flags import Direction
from taskc.core.propagating import PropagatingEitherWay
from taskc.core.solution import SubTrajectory
from taskc.core.state import InterfaceState
from taskc.stages._gen_common import declare_marker_ns, with_cost

__all__ = ["NoOp"]


class NoOp(PropagatingEitherWay):
    """Propagates the scene unchanged, cost 0 (carries properties, or always succeeds).

    Args:
        name: The stage's name.
        direction: FORWARD, BACKWARD, or None (resolved from the neighbours).
        marker_ns: Namespace of the markers (default: the name).
        cost: The cost term (YAML ``cost``; a CostTerm, callable or constant).
        **kwargs: Passed on to ``Stage`` (``forward_properties``, ``cost_term``).
    """

    def __init__(
        self,
        name: str = "no-op",
        direction: Direction | None = None,
        *,
        marker_ns: str | None = None,
        cost: CostTerm | CostFunction | float | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(name, direction, **with_cost(cost, kwargs))
        declare_marker_ns(self, marker_ns)

    def compute_forward(self, start: InterfaceState) -> None:
        """Send the start scene on."""
        self.send_forward(start, InterfaceState(start.scene), SubTrajectory(cost=0.0))

    def compute_backward(self, end: InterfaceState) -> None:
        """Send the end scene back."""
        self.send_backward(InterfaceState(end.scene), end, SubTrajectory(cost=0.0))
