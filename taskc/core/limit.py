"""LimitSolutions: a wrapper passing on only the best ``max_solutions`` of its child."""

from __future__ import annotations

import bisect
from typing import Any

from taskc.core.context import InitContext
from taskc.core.parallel import Wrapper
from taskc.core.properties import PropertyError
from taskc.core.solution import Solution, WrappedSolution
from taskc.core.stage import Stage

__all__ = ["LimitSolutions"]


def _cost(solution: Solution) -> float:
    return solution.cost


class LimitSolutions(Wrapper):
    """Forward at most ``max_solutions`` child solutions, cheapest buffered first.

    Lazy: child solutions are buffered (cost order) while forwarded + buffered is
    below the limit; each compute runs the child once (if it can) and forwards the
    best buffered solution. Once the limit is reached the child is not computed any
    more.

    Args:
        name: The stage's name.
        stage: The wrapped child.
        max_solutions: The limit (required, here or as a property).
        **kwargs: Passed on to ``Stage``.
    """

    kind = "limit_solutions"

    def __init__(
        self,
        name: str,
        stage: Stage | None = None,
        max_solutions: int | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(name, stage, **kwargs)
        self.properties.declare(
            "max_solutions", int, description="Number of solutions passed on at most."
        )
        if max_solutions is not None:
            self.properties.set("max_solutions", max_solutions)
        self._limit = 0
        self._buffer: list[Solution] = []
        self._forwarded = 0

    def reset(self) -> None:
        """Also forget the buffer and the count."""
        super().reset()
        self._buffer = []
        self._forwarded = 0

    def init(self, ctx: InitContext) -> None:
        """Read and check ``max_solutions``."""
        super().init(ctx)
        try:
            limit = self.require("max_solutions", anonymous=True)
        except PropertyError as exc:
            ctx.error(self, exc.message)
            return
        if limit < 0:
            ctx.error(self, f"max_solutions must be >= 0, not {limit}")
        self._limit = int(limit)

    def can_compute(self) -> bool:
        """Whether the limit is not reached and there is something to pass on."""
        if self._forwarded >= self._limit:
            return False
        child = self.child
        return bool(self._buffer) or (child is not None and child.can_compute())

    def compute(self) -> None:
        """Run the child once, then pass on the best buffered solution."""
        if self._forwarded >= self._limit:
            return
        child = self.child
        if child is not None and child.can_compute():
            child.run_compute()
        if self._buffer:
            best = self._buffer.pop(0)
            self._forwarded += 1
            self.lift_solution(WrappedSolution(best), best.start, best.end)

    def on_child_solution(self, child: Stage, solution: Solution) -> None:
        """Buffer the solution while there is room under the limit."""
        if self._forwarded + len(self._buffer) < self._limit:
            bisect.insort_right(self._buffer, solution, key=_cost)
