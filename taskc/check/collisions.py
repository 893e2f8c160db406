"""Dense collision checking of replayed motions, reporting each contact once per episode."""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
from numpy.typing import NDArray

from taskc.scene import PlanningScene

FloatArray = NDArray[np.float64]


MAX_DENSE_STATES = 1_000_000
"""The most interpolated states one motion may need (~70 MB for a 9-joint robot).

A real motion within its joint limits needs a few thousand; a file whose
waypoints are far apart (a doctored or damaged one) would otherwise make the
check allocate without bound.
"""


class TooDense(ValueError):
    """A motion whose waypoints are too far apart to check densely.

    Attributes:
        count: The interpolated states it would need.
    """

    def __init__(self, count: float) -> None:
        super().__init__(f"{count:.3g} dense states")
        self.count = count


def densify(
    times: FloatArray, states: FloatArray, max_steps: FloatArray, limit: int = MAX_DENSE_STATES
) -> tuple[FloatArray, FloatArray]:
    """Waypoints plus linearly interpolated states, no joint moving more than its step.

    Args:
        times: Waypoint times, shape ``(N,)``.
        states: Full robot states at the waypoints, shape ``(N, nq)``.
        max_steps: Largest motion per joint between two returned states, ``(nq,)``.
        limit: The most states to return.

    Returns:
        Times ``(M,)`` and states ``(M, nq)``, the waypoints included, in order.

    Raises:
        TooDense: More than ``limit`` states would be needed.
    """
    if len(states) < 2:
        return times.copy(), states.copy()
    steps = np.ceil(np.max(np.abs(np.diff(states, axis=0)) / max_steps, axis=1))
    total = float(np.sum(np.maximum(steps, 1.0))) + 1.0
    if not total <= limit:  # NaN too
        raise TooDense(total)
    counts = np.maximum(1, steps.astype(int))
    out_t = [times[:1]]
    out_q = [states[:1]]
    for i, n in enumerate(counts):
        fractions = np.arange(1, n + 1, dtype=float) / n
        out_t.append(times[i] + fractions * (times[i + 1] - times[i]))
        out_q.append(states[i] + fractions[:, None] * (states[i + 1] - states[i]))
    return np.concatenate(out_t), np.vstack(out_q)


def describe_pair(scene: PlanningScene, pair: tuple[str, str]) -> str:
    """``"panda_hand collides with table"``: robot links first, then held objects."""

    def rank(name: str) -> int:
        if name in scene.links:
            return 0
        return 1 if name in scene.attached else 2

    def label(name: str) -> str:
        held = scene.attached.get(name)
        return f"{name} (held by {held.link})" if held is not None else name

    a, b = sorted(pair, key=lambda n: (rank(n), n))
    return f"{label(a)} collides with {label(b)}"


class CollisionTracker:
    """Follows collisions along a replayed solution; reports a pair when it starts touching.

    A pair in contact over many consecutive states (or across a join) is one
    episode and one finding; it is reported again only after it came free.
    """

    def __init__(self) -> None:
        self._active: set[tuple[str, str]] = set()
        self.checked = 0

    def check(
        self, scene: PlanningScene, times: Iterable[float | None], states: FloatArray
    ) -> list[tuple[float | None, str]]:
        """Check ``states`` in order in ``scene``; the new contacts as ``(time, message)``.

        Args:
            scene: The scene (objects, attachments, ACM) the states move in.
            times: The time of each state (None where it has none).
            states: Full robot states, shape ``(M, nq)``.
        """
        batch = np.ascontiguousarray(states, dtype=float)
        self.checked += len(batch)
        found: list[tuple[float | None, str]] = []
        # Touching (an object resting on a table) is not a collision, as for the
        # planner's scene stages; penetration beyond the tolerance is.
        for t, q in zip(times, batch, strict=True):
            pairs = set(scene.penetrating_pairs(q))
            for pair in sorted(pairs - self._active):
                found.append((t, describe_pair(scene, pair)))
            self._active = pairs
        return found
