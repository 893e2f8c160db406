"""Path shortcutting with batched validity checks: vertex reduction and random shortcuts.

OMPL's ``PathSimplifier`` calls the Python validity callback once per state and
spends most of a Panda planning request on it. This simplifier does the two
steps that matter for joint-space paths, checking every candidate segment with
one batched call at a weighted step (``max_link_step``; the OMPL solver passes
``shortcut_link_step``, coarser than the dense re-check's, which follows and
has the last word):

1. *vertex reduction* (string pulling): from each kept vertex, jump to the
   last vertex if the straight segment to it is valid, else try the vertex
   halfway there, and so on (a few checks per vertex even on the dense paths of
   constrained planning, where trying every vertex took seconds);
2. *random shortcuts*: pick two points on the path (uniformly by arc length,
   from the request's generator) and replace the part between them by a
   straight segment when that is valid and shorter.

Deterministic for a given generator state, and bounded by a time budget.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import numpy as np

from taskc.solvers.base import FloatArray

SegmentCheck = Callable[[FloatArray], bool]
"""Validity of all states of a dense segment ``(M, dof)`` at once."""

#: Random shortcut attempts after vertex reduction.
SHORTCUT_ATTEMPTS = 25


def shortcut_path(
    path: FloatArray,
    all_valid: SegmentCheck,
    weights: FloatArray,
    max_link_step: float,
    rng: np.random.Generator,
    *,
    attempts: int = SHORTCUT_ATTEMPTS,
    time_budget_s: float = 0.05,
) -> FloatArray:
    """A shorter valid path with the same endpoints.

    Args:
        path: Waypoints ``(N, dof)``; its segments are assumed valid.
        all_valid: Whether every row of a ``(M, dof)`` array is a valid state.
        weights: Reach weights of the columns (m per unit), for segment subdivision.
        max_link_step: Weighted step (m) at which segments are checked.
        rng: Source of the random shortcut points.
        attempts: Random shortcut attempts.
        time_budget_s: Stop trying shortcuts after this long (the result is
            then no longer reproducible; the budget is far above the usual cost).

    Returns:
        The new waypoints (the input's first and last rows exactly).
    """
    deadline = time.perf_counter() + time_budget_s

    def segment_ok(a: FloatArray, b: FloatArray) -> bool:
        return all_valid(segment_interior(a, b, weights, max_link_step))

    points = _reduce_vertices(np.asarray(path, dtype=float), segment_ok)
    cumulative = _cumulative(points, weights)
    for _ in range(attempts):
        if len(points) < 3 or time.perf_counter() > deadline:
            break
        shorter = _random_shortcut(points, cumulative, segment_ok, weights, rng)
        if shorter is not None:
            points = shorter
            cumulative = _cumulative(points, weights)
    return points


def segment_interior(
    a: FloatArray, b: FloatArray, weights: FloatArray, max_link_step: float
) -> FloatArray:
    """The states strictly between ``a`` and ``b`` at which a segment is checked.

    The inner rows of :func:`~taskc.solvers.dense_check.subdivide` of the two
    states (the same values), without its bookkeeping for many segments.
    """
    count = max(1, math.ceil(float(np.abs(b - a) @ weights) / max_link_step - 1e-9))
    fraction = np.arange(1, count) / count
    return np.asarray(a + (b - a) * fraction[:, np.newaxis], dtype=float)


def _cumulative(path: FloatArray, weights: FloatArray) -> FloatArray:
    """Weighted arc length at each waypoint."""
    lengths = np.abs(np.diff(path, axis=0)) @ weights
    return np.concatenate([[0.0], np.cumsum(lengths)])


def _reduce_vertices(
    path: FloatArray, segment_ok: Callable[[FloatArray, FloatArray], bool]
) -> FloatArray:
    kept = [0]
    i = 0
    n = len(path)
    while i < n - 1:
        j = n - 1
        while j > i + 1 and not segment_ok(path[i], path[j]):
            j = i + (j - i) // 2
        kept.append(j)
        i = j
    return path[kept]


def _random_shortcut(
    path: FloatArray,
    cumulative: FloatArray,
    segment_ok: Callable[[FloatArray, FloatArray], bool],
    weights: FloatArray,
    rng: np.random.Generator,
) -> FloatArray | None:
    """``path`` with one random shortcut, or None when the attempt fails."""
    total = float(cumulative[-1])
    if total <= 0:
        return None
    u, v = np.sort(rng.uniform(0.0, total, 2))
    last = len(path) - 2
    ia = min(int(np.searchsorted(cumulative, u, side="right") - 1), last)
    ib = min(int(np.searchsorted(cumulative, v, side="right") - 1), last)
    if ia == ib:
        return None
    a = _point(path, cumulative, ia, u)
    b = _point(path, cumulative, ib, v)
    old = (cumulative[ia + 1] - u) + (cumulative[ib] - cumulative[ia + 1]) + (v - cumulative[ib])
    new = float(np.abs(b - a) @ weights)
    if new >= old - 1e-12 or not segment_ok(a, b):
        return None
    return np.vstack([path[: ia + 1], a, b, path[ib + 1 :]])


def _point(path: FloatArray, cumulative: FloatArray, k: int, at: float) -> FloatArray:
    span = cumulative[k + 1] - cumulative[k]
    f = 0.0 if span <= 0 else (at - cumulative[k]) / span
    return np.asarray(path[k] + f * (path[k + 1] - path[k]))
