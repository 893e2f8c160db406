"""Cost terms: how a stage or container computes the cost of its solutions."""

from __future__ import annotations

import inspect
from collections.abc import Callable
from typing import Any, TypeAlias

from taskc.core.solution import Solution, SolutionSequence, SubTrajectory, WrappedSolution

__all__ = [
    "Constant",
    "CostFunction",
    "CostTerm",
    "LambdaCostTerm",
    "TrajectoryCostTerm",
    "as_cost_term",
]

CostFunction: TypeAlias = Callable[[SubTrajectory], "float | tuple[float, str]"]
"""A user cost callable: returns a cost, or ``(cost, comment)``."""


class CostTerm:
    """The default cost term: keeps the cost the solution already has.

    Subclasses override one of the three dispatch methods. For a sequence the solution
    cost is the sum of its children's; for a wrapped one, the cost it was given.
    Each method returns ``(cost, comment)``; a non-empty comment is appended to the
    solution's comment.
    """

    def __call__(self, solution: Solution) -> tuple[float, str]:
        """Evaluate the term on ``solution`` (dispatching on its type)."""
        if isinstance(solution, SubTrajectory):
            return self.of_sub_trajectory(solution)
        if isinstance(solution, SolutionSequence):
            return self.of_sequence(solution)
        if isinstance(solution, WrappedSolution):
            return self.of_wrapped(solution)
        return solution.cost, ""

    def of_sub_trajectory(self, s: SubTrajectory) -> tuple[float, str]:
        """Cost of a primitive solution."""
        return s.cost, ""

    def of_sequence(self, s: SolutionSequence) -> tuple[float, str]:
        """Cost of a serial container's solution."""
        return s.cost, ""

    def of_wrapped(self, s: WrappedSolution) -> tuple[float, str]:
        """Cost of a lifted solution."""
        return s.cost, ""


class Constant(CostTerm):
    """The same cost for any solution; on a container it overrides the whole sequence."""

    def __init__(self, cost: float) -> None:
        self.cost = float(cost)

    def __call__(self, solution: Solution) -> tuple[float, str]:
        """``self.cost``, whatever the solution."""
        return self.cost, ""

    def __repr__(self) -> str:
        return f"Constant({self.cost:g})"


class TrajectoryCostTerm(CostTerm):
    """A term computed on primitive solutions only.

    On a sequence it sums the term over the sub-solutions (recursively), joining their
    comments with ", "; on a wrapped solution it evaluates the wrapped one.
    """

    def of_sub_trajectory(self, s: SubTrajectory) -> tuple[float, str]:
        """Override: the cost of one primitive solution."""
        raise NotImplementedError

    def of_sequence(self, s: SolutionSequence) -> tuple[float, str]:
        """Sum over the children."""
        total = 0.0
        comments: list[str] = []
        for child in s.solutions:
            cost, comment = self(child)
            total += cost
            if comment:
                comments.append(comment)
        return total, ", ".join(comments)

    def of_wrapped(self, s: WrappedSolution) -> tuple[float, str]:
        """The term of the wrapped solution."""
        return self(s.wrapped)


class LambdaCostTerm(TrajectoryCostTerm):
    """A user callable on primitive solutions, returning a cost or ``(cost, comment)``."""

    def __init__(self, function: CostFunction) -> None:
        self.function = function

    def of_sub_trajectory(self, s: SubTrajectory) -> tuple[float, str]:
        """Call the function."""
        result: Any = self.function(s)
        if isinstance(result, tuple):
            cost, comment = result
            return float(cost), str(comment)
        return float(result), ""

    def __repr__(self) -> str:
        name = getattr(self.function, "__name__", type(self.function).__name__)
        return f"LambdaCostTerm({name})"


def as_cost_term(term: CostTerm | CostFunction | float | None) -> CostTerm | None:
    """Normalize what a user passes as a cost term.

    A CostTerm is kept, a number becomes ``Constant``, a callable ``LambdaCostTerm``
    and None means the default (keep the stage's cost).

    Raises:
        TypeError: Anything else, or a callable that does not take one argument.
    """
    if term is None or isinstance(term, CostTerm):
        return term
    if isinstance(term, bool):
        raise TypeError("a cost term cannot be a bool")
    if isinstance(term, int | float):
        return Constant(float(term))
    if callable(term):
        try:
            inspect.signature(term).bind(None)
        except TypeError as exc:
            raise TypeError(f"a cost callable must take one solution argument: {exc}") from exc
        except ValueError:  # builtins without a signature
            pass
        return LambdaCostTerm(term)
    raise TypeError(f"not a cost term: {term!r}")
