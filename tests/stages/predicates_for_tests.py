"""Predicates loaded by ``module:function`` in the predicate_filter tests."""

from __future__ import annotations

from taskc.core import Solution


def cheap(solution: Solution) -> tuple[bool, str]:
    """Accept solutions cheaper than 2."""
    if solution.cost < 2.0:
        return True, ""
    return False, f"cost {solution.cost:g} is too high"


def always(solution: Solution) -> bool:
    """Accept everything."""
    return True


NOT_CALLABLE = 3
