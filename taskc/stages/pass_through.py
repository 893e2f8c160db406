"""PassThrough: passes the child's solutions on, re-costed by its cost term (MTC)."""

from __future__ import annotations

from typing import Any

from taskc.core.cost import CostFunction, CostTerm
from taskc.core.parallel import Wrapper
from taskc.core.stage import Stage
from taskc.stages._gen_common import declare_marker_ns, declare_pass_through, with_cost

__all__ = ["PassThrough"]


class PassThrough(Wrapper):
    """Lifts every child solution unchanged; its ``cost_term`` may transform the cost.

    Args:
        name: The stage's name.
        stage: The wrapped stage.
        marker_ns: Namespace of the markers (default: the name).
        cost: The cost term (YAML ``cost``; a CostTerm, callable or constant).
        **kwargs: Passed on to ``Stage`` (``cost_term``: the cost transform).
    """

    def __init__(
        self,
        name: str = "pass through",
        stage: Stage | None = None,
        *,
        marker_ns: str | None = None,
        cost: CostTerm | CostFunction | float | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(name, stage, **with_cost(cost, kwargs))
        declare_marker_ns(self, marker_ns)
        declare_pass_through(self)
