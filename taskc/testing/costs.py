"""Scripted cost sequences for mockup stages (MTC's ``PredefinedCosts``)."""

from __future__ import annotations

import math
from collections.abc import Iterable

__all__ = ["INF", "CostsLike", "PredefinedCosts", "as_costs"]

INF = math.inf


class PredefinedCosts:
    """Hands out costs from a list.

    Args:
        costs: The costs, in order.
        finite: If True, each cost is used once and the list then is exhausted; if
            False, the last cost repeats forever.
    """

    def __init__(self, costs: Iterable[float], finite: bool = True) -> None:
        self._costs = [float(c) for c in costs]
        self.finite = finite
        if not finite and not self._costs:
            raise ValueError("a constant cost list needs at least one cost")

    def __repr__(self) -> str:
        kind = "finite" if self.finite else "constant"
        return f"PredefinedCosts({self._costs!r}, {kind})"

    @classmethod
    def constant(cls, cost: float) -> PredefinedCosts:
        """``cost`` forever."""
        return cls([cost], finite=False)

    @classmethod
    def single(cls, cost: float) -> PredefinedCosts:
        """``cost`` once."""
        return cls([cost], finite=True)

    def exhausted(self) -> bool:
        """Whether a finite list has been used up."""
        return self.finite and not self._costs

    def cost(self) -> float:
        """The next cost.

        Raises:
            IndexError: The finite list is exhausted.
        """
        if self.finite:
            if not self._costs:
                raise IndexError("predefined costs exhausted")
            return self._costs.pop(0)
        if len(self._costs) > 1:
            return self._costs.pop(0)
        return self._costs[0]


CostsLike = PredefinedCosts | Iterable[float] | float
"""A PredefinedCosts, a list (finite) or a number (constant)."""


def as_costs(costs: CostsLike) -> PredefinedCosts:
    """Normalize: a list is finite, a number constant."""
    if isinstance(costs, PredefinedCosts):
        return costs
    if isinstance(costs, int | float):
        return PredefinedCosts.constant(float(costs))
    return PredefinedCosts(costs, finite=True)
