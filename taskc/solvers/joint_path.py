"""Joint-space path helpers: densification and dense validity re-checks."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


def _as_path(path: ArrayLike) -> FloatArray:
    array = np.asarray(path, dtype=float)
    if array.ndim == 1:
        array = array[np.newaxis, :]
    if array.ndim != 2:
        raise ValueError(f"a path must have shape (N, dof), got {array.shape}")
    return array


def segment_counts(path: ArrayLike, max_step: float) -> NDArray[np.int64]:
    """Number of sub-steps per segment so that no joint moves more than ``max_step``.

    Args:
        path: Waypoints, shape ``(N, dof)``.
        max_step: Largest allowed change of any single joint per step (rad or m),
            i.e. the step is measured in the infinity norm, as MTC's ``max_step``.

    Returns:
        Shape ``(N - 1,)``: at least 1 per segment.
    """
    if not max_step > 0.0:
        raise ValueError(f"max_step must be positive, got {max_step}")
    q = _as_path(path)
    if len(q) < 2:
        return np.zeros(0, dtype=np.int64)
    spans = np.abs(np.diff(q, axis=0)).max(axis=1)
    return np.maximum(1, np.ceil(spans / max_step - 1e-9)).astype(np.int64)


def densify(path: ArrayLike, max_step: float) -> FloatArray:
    """Insert linearly interpolated waypoints so that no joint steps more than ``max_step``.

    The original waypoints are kept exactly (they are the planner's vertices);
    the inserted points lie on the straight joint-space segments between them.

    Args:
        path: Waypoints, shape ``(N, dof)``.
        max_step: Largest change of any single joint between consecutive output
            points (infinity norm; rad for revolute, m for prismatic joints).

    Returns:
        The dense path, shape ``(M, dof)`` with ``M >= N``; a copy.
    """
    q = _as_path(path)
    if len(q) < 2:
        return q.copy()
    counts = segment_counts(q, max_step)
    pieces: list[FloatArray] = []
    for a, b, n in zip(q[:-1], q[1:], counts, strict=True):
        t = np.arange(n, dtype=float)[:, np.newaxis] / n
        pieces.append(a + (b - a) * t)
    pieces.append(q[-1:])
    return np.vstack(pieces)


def validate_path_dense(
    path: ArrayLike, is_valid: Callable[[FloatArray], bool], max_step: float
) -> int | None:
    """Check a path densely, waypoints included; return where it first fails.

    The path is densified with :func:`densify` (every original waypoint is kept)
    and each point is passed to ``is_valid`` in path order, stopping at the
    first invalid one.

    Args:
        path: Waypoints, shape ``(N, dof)``.
        is_valid: Validity of one configuration (collision, bounds, ...).
        max_step: Largest joint step between checked points (infinity norm).

    Returns:
        None if every checked point is valid, otherwise the index of the first
        invalid point in ``densify(path, max_step)``.
    """
    for index, point in enumerate(densify(path, max_step)):
        if not is_valid(point):
            return index
    return None
