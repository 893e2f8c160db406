"""Validation of planning inputs: shapes, joint bounds, start and goal states."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from taskc.solvers.path_constraint import PathConstraint

FloatArray = NDArray[np.float64]

#: States closer than this (joint-space L2) to a bound are clipped onto it
#: instead of being reported out of bounds.
BOUNDS_TOLERANCE = 1e-9


def joint_bounds(lower: ArrayLike, upper: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Lower and upper joint bounds as ``(dof,)`` arrays.

    Raises:
        ValueError: Shapes differ, a bound is not finite, or ``upper <= lower``.
    """
    lo = np.asarray(lower, dtype=float).reshape(-1)
    hi = np.asarray(upper, dtype=float).reshape(-1)
    if lo.shape != hi.shape or lo.size == 0:
        raise ValueError(f"lower and upper bounds differ in shape: {lo.shape} vs {hi.shape}")
    if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi)) and np.all(hi > lo)):
        raise ValueError("joint bounds must be finite with upper > lower for every joint")
    return lo, hi


def configuration(q: ArrayLike, dof: int, what: str) -> FloatArray:
    """``q`` as a finite ``(dof,)`` array (a copy); ``what`` names it in errors.

    Raises:
        ValueError: Wrong length or non-finite values.
    """
    array = np.asarray(q, dtype=float).reshape(-1)
    if array.shape != (dof,):
        raise ValueError(f"{what} has {array.size} values for {dof} joints")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{what} has non-finite values")
    return array.copy()


def _out_of_bounds(q: FloatArray, lo: FloatArray, hi: FloatArray) -> str:
    for j, (v, a, b) in enumerate(zip(q, lo, hi, strict=True)):
        if v < a - BOUNDS_TOLERANCE:
            return f"joint {j} = {v:.4g} < {a:.4g}"
        if v > b + BOUNDS_TOLERANCE:
            return f"joint {j} = {v:.4g} > {b:.4g}"
    return ""


def _problem(
    q: FloatArray,
    lo: FloatArray,
    hi: FloatArray,
    check: Callable[[FloatArray], bool],
    constraint: PathConstraint | None,
    explain: Callable[[FloatArray], str] | None,
) -> str:
    """Why ``q`` cannot be a start or goal ("" when it can)."""
    where = _out_of_bounds(q, lo, hi)
    if where:
        return f"out of bounds: {where}"
    if not check(np.clip(q, lo, hi)):
        detail = explain(q) if explain is not None else ""
        return "in collision" + (f": {detail}" if detail else "")
    if constraint is not None:
        residual = constraint.residual(q)
        if residual > constraint.tolerance:
            return (
                f"violates the path constraint (residual {residual:.3g} > "
                f"tolerance {constraint.tolerance:.3g})"
            )
    return ""


def check_start(
    q: FloatArray,
    lo: FloatArray,
    hi: FloatArray,
    check: Callable[[FloatArray], bool],
    constraint: PathConstraint | None,
    explain: Callable[[FloatArray], str] | None,
) -> str:
    """Why ``q`` cannot start a plan, e.g. ``"start state in collision"``; "" if it can."""
    problem = _problem(q, lo, hi, check, constraint, explain)
    return f"start state {problem}" if problem else ""


def check_goals(
    goals: list[FloatArray],
    lo: FloatArray,
    hi: FloatArray,
    check: Callable[[FloatArray], bool],
    constraint: PathConstraint | None,
    explain: Callable[[FloatArray], str] | None,
) -> tuple[list[int], list[str]]:
    """The indices of usable goals, and why each other goal is not usable.

    Goals are numbered (``"goal state 2 out of bounds: ..."``) when there are
    several, and called ``"goal state"`` when there is one.
    """
    usable: list[int] = []
    notes: list[str] = []
    for i, q in enumerate(goals):
        problem = _problem(q, lo, hi, check, constraint, explain)
        if problem:
            label = "goal state" if len(goals) == 1 else f"goal state {i}"
            notes.append(f"{label} {problem}")
        else:
            usable.append(i)
    return usable, notes
