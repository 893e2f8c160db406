"""Dense re-check of solver output: no robot point moves more than ~1 cm between checks.

Every trajectory a solver returns passes through :func:`check_trajectory` before
it is accepted. The joint-space step between checked states is derived per
robot from its geometry (:mod:`taskc.solvers.reach`): a straight segment ``Δq``
is split into ``ceil(Σ_i w_i |Δq_i| / max_link_step)`` pieces, so no point of the
robot or of an attached object travels more than ``max_link_step`` between two
checked states, whatever the configuration. A trajectory is the
piecewise-linear joint motion through its waypoints (as MoveIt interpolates
one); the solvers sample their timed output densely enough
(:mod:`taskc.solvers.finish`) that this polyline follows the time profile.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from taskc.scene import PlanningScene
from taskc.solvers.reach import reach_weights

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

#: Default largest distance (m) any point of the robot moves between two checks.
MAX_LINK_STEP = 0.01

StateProblem = Callable[[FloatArray], str]
"""An extra test of a full state (e.g. a path constraint): "" when fine, else why not."""

#: Joint positions may exceed a limit by this much (rad or m) before a check fails.
LIMIT_TOLERANCE = 1e-6


@dataclass(frozen=True)
class DenseCheck:
    """The verdict of a dense re-check; ``ok`` or where and why it failed.

    Attributes:
        ok: Whether every checked state is collision-free and within limits.
        comment: Empty when ok; else e.g. ``"collision between waypoints 12 and 13
            (t = 0.53 s): panda_hand - obstacle"``.
        checks: Number of states checked.
        segment: Index ``k`` of the input segment (waypoint ``k`` to ``k + 1``)
            holding the first bad state, or None.
        state: The first bad state (full ``q``), or None.
        pairs: The colliding name pairs at that state (empty for a limit violation).
    """

    ok: bool
    comment: str = ""
    checks: int = 0
    segment: int | None = None
    state: FloatArray | None = None
    pairs: tuple[tuple[str, str], ...] = ()


def subdivide(
    states: FloatArray, weights: FloatArray, max_link_step: float
) -> tuple[FloatArray, IntArray]:
    """Split each segment so that its weighted length ``Σ w_i |Δq_i|`` is at most the step.

    Args:
        states: Waypoints ``(N, n)``.
        weights: Per-column bound (m per unit), shape ``(n,)``.
        max_link_step: The largest weighted step (m).

    Returns:
        The dense states (every input waypoint kept) and, for each, the input
        segment it belongs to (the last waypoint belongs to segment ``N - 2``).
    """
    if len(states) < 2:
        return states.copy(), np.zeros(len(states), dtype=np.int64)
    lengths = np.abs(np.diff(states, axis=0)) @ weights
    counts = np.maximum(1, np.ceil(lengths / max_link_step - 1e-9)).astype(np.int64)
    segment = np.repeat(np.arange(len(counts)), counts)
    starts = np.concatenate([[0], np.cumsum(counts)[:-1]])
    fraction = (np.arange(int(counts.sum())) - starts[segment]) / counts[segment]
    a = states[segment]
    dense = a + (states[segment + 1] - a) * fraction[:, np.newaxis]
    dense = np.vstack([dense, states[-1:]])
    return dense, np.append(segment, len(counts) - 1)


@functools.lru_cache(maxsize=512)
def bisection_order(count: int) -> IntArray:
    """Indices ``0..count-1`` midpoint first, then the quarter points, and so on.

    Checking a segment's states in this order finds a collision in its middle
    after a few checks instead of after half of them.
    """
    order: list[int] = []
    queue = [(0, count - 1)]
    head = 0
    while head < len(queue):
        lo, hi = queue[head]
        head += 1
        if lo > hi:
            continue
        mid = (lo + hi) // 2
        order.append(mid)
        queue.append((lo, mid - 1))
        queue.append((mid + 1, hi))
    result = np.array(order, dtype=np.int64)
    result.setflags(write=False)
    return result


def check_states(
    scene: PlanningScene,
    states: FloatArray,
    *,
    max_link_step: float = MAX_LINK_STEP,
    times: FloatArray | None = None,
    extra: StateProblem | None = None,
) -> DenseCheck:
    """Check the polyline through full states ``(N, nq)`` densely: limits and collisions.

    Args:
        scene: The scene to check in (objects, attached objects, allowed pairs).
        states: Full robot states, shape ``(N, nq)``.
        max_link_step: Largest distance (m) a robot point moves between checks.
        times: Optional time of each waypoint, for the comment.
        extra: Optional further test of every checked state (path constraints).
    """
    robot = scene.robot
    states = np.atleast_2d(np.asarray(states, dtype=float))
    dense, segment = subdivide(states, reach_weights(scene), max_link_step)
    lower = np.asarray(robot.model.lowerPositionLimit) - LIMIT_TOLERANCE
    upper = np.asarray(robot.model.upperPositionLimit) + LIMIT_TOLERANCE
    outside = np.flatnonzero(np.any((dense < lower) | (dense > upper), axis=1))
    first_outside = int(outside[0]) if len(outside) else len(dense)
    if extra is not None:
        for k in range(first_outside):
            problem = extra(dense[k])
            if problem:
                where = _where(int(segment[k]), len(states), times)
                return DenseCheck(
                    False, f"state {where} that {problem}", k + 1, int(segment[k]), dense[k].copy()
                )
    if scene.all_valid(dense[:first_outside]):
        if first_outside == len(dense):
            return DenseCheck(True, checks=len(dense))
        return _limit_failure(scene, dense, segment, first_outside, len(states), times)
    bad = int(np.argmin(scene.are_valid(dense[:first_outside])))
    pairs = tuple(scene.colliding_pairs(dense[bad]))
    where = _where(segment[bad], len(states), times)
    named = ", ".join(f"{a} - {b}" for a, b in pairs) or "unknown pair"
    return DenseCheck(
        False,
        f"collision {where}: {named}",
        bad + 1,
        int(segment[bad]),
        dense[bad].copy(),
        pairs,
    )


def check_trajectory(
    scene: PlanningScene,
    positions: FloatArray,
    joint_indices: IntArray,
    *,
    times: FloatArray | None = None,
    max_link_step: float = MAX_LINK_STEP,
    extra: StateProblem | None = None,
) -> DenseCheck:
    """Check a group trajectory (waypoints ``(N, dof)``) densely, other joints at ``scene.q``.

    A trajectory means the piecewise-linear joint-space motion through its
    waypoints (as MoveIt interpolates a ``RobotTrajectory``); that polyline is
    checked with :func:`check_states`.
    """
    full = _expand(scene.q, joint_indices, np.atleast_2d(positions))
    return check_states(scene, full, max_link_step=max_link_step, times=times, extra=extra)


def _expand(base: FloatArray, joint_indices: IntArray, positions: FloatArray) -> FloatArray:
    full = np.repeat(np.asarray(base, dtype=float)[np.newaxis, :], len(positions), axis=0)
    full[:, joint_indices] = positions
    return full


def _where(segment: int, num_points: int, times: FloatArray | None) -> str:
    if num_points < 2:
        return "at the only waypoint"
    when = f" (t = {times[segment]:.3f} s)" if times is not None else ""
    return f"between waypoints {segment} and {segment + 1} of {num_points}{when}"


def _limit_failure(
    scene: PlanningScene,
    dense: FloatArray,
    segment: IntArray,
    index: int,
    num_points: int,
    times: FloatArray | None,
) -> DenseCheck:
    robot = scene.robot
    q = dense[index]
    lower = np.asarray(robot.model.lowerPositionLimit)
    upper = np.asarray(robot.model.upperPositionLimit)
    excess = np.maximum(lower - q, q - upper)
    j = int(np.argmax(excess))
    name = robot.model.names[_joint_id(scene, j)]
    side = f"< {lower[j]:.4g}" if q[j] < lower[j] else f"> {upper[j]:.4g}"
    where = _where(int(segment[index]), num_points, times)
    return DenseCheck(
        False,
        f"joint limit exceeded {where}: {name} = {q[j]:.4g} {side}",
        index + 1,
        int(segment[index]),
        q.copy(),
    )


def _joint_id(scene: PlanningScene, variable: int) -> int:
    model = scene.robot.model
    for j in range(1, model.njoints):
        if model.joints[j].nq > 0 and model.joints[j].idx_q == variable:
            return j
    return 0
