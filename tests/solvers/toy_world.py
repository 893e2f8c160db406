"""A 2-D toy world for planner tests: the unit square with a wall and an optional cage."""

from __future__ import annotations

import numpy as np

LOWER = np.zeros(2)
UPPER = np.ones(2)
START = np.array([0.1, 0.1])
GOAL = np.array([0.9, 0.1])
#: The wall x in [0.45, 0.55], y in [0, 0.8]: the straight line is blocked.
WALL = (np.array([0.45, 0.0]), np.array([0.55, 0.8]))
#: A closed square ring around (0.85, 0.85): its inside is unreachable.
CAGE_CENTER = np.array([0.85, 0.85])
#: Planning inflates obstacles by this much, so dense re-checks against the
#: true obstacles never find a grazing contact between checked states.
PADDING = 0.005


def in_box(q: np.ndarray, box: tuple[np.ndarray, np.ndarray], pad: float) -> bool:
    lo, hi = box
    return bool(np.all(q >= lo - pad) and np.all(q <= hi + pad))


def is_valid(q: np.ndarray, pad: float = PADDING, cage: bool = False) -> bool:
    """Outside the wall (and the cage's ring), inflated by ``pad``."""
    if in_box(q, WALL, pad):
        return False
    if cage:
        ring = np.abs(q - CAGE_CENTER).max()
        if 0.07 - pad <= ring <= 0.09 + pad:
            return False
    return True


def is_valid_true(q: np.ndarray) -> bool:
    """The true obstacles, for independent dense re-checks."""
    return is_valid(q, pad=0.0)


def is_valid_batch(points: np.ndarray) -> np.ndarray:
    lo, hi = WALL
    inside = np.all((points >= lo - PADDING) & (points <= hi + PADDING), axis=1)
    return ~inside
