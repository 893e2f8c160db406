"""TOPP-RA's two passes for joint velocity and acceleration limits, in closed form.

TOPP-RA (Pham & Pham, "A new approach to time-optimal path parameterization
based on reachability analysis", IEEE T-RO 2018) finds the fastest path speed
on a grid ``s_0 < … < s_N``. Its unknowns at stage ``i`` are the squared path
speed ``x_i = ṡ²`` and the path acceleration ``u_i = s̈`` (constant up to the
next gridpoint, so ``x_{i+1} = x_i + 2 Δ_i u_i``). A joint with path
derivatives ``q'``, ``q''`` then moves with

* velocity ``q' √x``, limited by ``|q'| √x ≤ v``, and
* acceleration ``q' u + q'' x``, limited by ``|q' u + q'' x| ≤ a``.

The algorithm computes, backwards from ``x_N = 0``, the *controllable set*
``K_i`` of the ``x_i`` from which the end can still be reached within the
limits, then goes forward from ``x_0 = 0`` taking the largest ``u_i`` that
stays controllable. Like toppra's default ("interpolation") scheme, stage
``i`` keeps the acceleration limits at both ends of its interval; at
``s_{i+1}`` they read ``|(q' + 2 Δ q'') u + q'' x| ≤ a`` with the derivatives
there. toppra solves each step as a small linear program; with only these two
limit kinds each step has an exact answer:

* ``x = u = 0`` satisfies every limit, so every ``K_i`` starts at 0, and
  only its upper end ``h_i`` has to be found;
* writing ``c = a / |q'|`` and ``β = q'' / q'``, each acceleration limit allows
  ``-c - β x ≤ u ≤ c - β x``; eliminating ``u`` (Fourier–Motzkin) from each
  pair of these bounds and from ``0 ≤ x + 2 Δ u ≤ h_{i+1}`` leaves bounds
  on ``x`` alone. All of them but one kind do not depend on ``h_{i+1}`` and
  are computed for every stage at once; the rest make
  ``h_i = min(S_i, min_j (2 Δ c_j + h_{i+1}) / (1 - 2 Δ β_j))`` over the
  limits with ``2 Δ β_j < 1``;
* forward, the largest ``u_i`` at ``x_i`` is the least of the limits'
  ``c_j - β_j x_i`` and ``(h_{i+1} - x_i) / (2 Δ)``.

A joint with ``q' = 0`` at a gridpoint constrains only ``x`` there
(``|q''| x ≤ a``). The answers are those of a general linear-program solver
to 1e-6 and agree with toppra's to its tolerances
(``tests/timing/test_reachability.py``), at about a seventh of toppra's time
for 100 gridpoints. Like toppra's, the greedy forward pass can come to a near
stop at a gridpoint where the path turns sharply (the limits at ``s_{i+1}``
then bind the largest ``x_i``); the profile stays valid.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

#: ``|q'|`` at or below this counts as zero: the joint then limits ``x`` only.
TANGENT_EPSILON = 1e-12


def fastest_speed_squared(
    gridpoints: FloatArray,
    first: FloatArray,
    second: FloatArray,
    velocity_limits: FloatArray,
    acceleration_limits: FloatArray,
) -> FloatArray:
    """The time-optimal rest-to-rest squared path speed at each gridpoint.

    Args:
        gridpoints: ``s_0 < … < s_N``, shape ``(N + 1,)``.
        first: ``q'(s_i)``, shape ``(N + 1, dof)``.
        second: ``q''(s_i)``, shape ``(N + 1, dof)``.
        velocity_limits: Positive ``v`` per joint, shape ``(dof,)``.
        acceleration_limits: Positive ``a`` per joint, shape ``(dof,)``.

    Returns:
        ``x_i = ṡ(s_i)²``, shape ``(N + 1,)``, zero at both ends.
    """
    steps = 2.0 * np.diff(gridpoints)
    # toppra's "interpolation" scheme: stage i also keeps the acceleration limits at
    # s_{i+1}, where q' u + q'' x_{i+1} = (q' + 2Δ q'') u + q'' x.
    ahead_first = first.copy()
    ahead_first[:-1] = first[1:] + steps[:, np.newaxis] * second[1:]
    ahead_second = second.copy()
    ahead_second[:-1] = second[1:]
    c, beta, static = _stage_terms(
        np.hstack([first, ahead_first]),
        np.hstack([second, ahead_second]),
        velocity_limits,
        acceleration_limits,
    )
    upper = _controllable_upper(c, beta, static, steps)
    return _forward(c, beta, upper, steps)


def _controllable_upper(
    c: FloatArray, beta: FloatArray, static: FloatArray, steps: FloatArray
) -> FloatArray:
    """The upper ends ``h_i`` of the controllable sets, backwards from ``h_N = 0``."""
    d = steps[:, np.newaxis]
    c, beta = c[:-1], beta[:-1]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        # u >= -x / 2Δ (from 0 <= x + 2Δu) under a joint's u <= c - βx: (2Δβ - 1) x <= 2Δc.
        rising = d * beta - 1.0
        reach_zero = np.where(rising > 0.0, d * c / rising, np.inf).min(axis=1)
        # A joint's u >= -c - βx under x + 2Δu <= h: (1 - 2Δβ) x <= 2Δc + h.
        falling = 1.0 - d * beta
        limited = (falling > 0.0) & np.isfinite(c)
        offset = np.where(limited, d * c / falling, np.inf)
        slope = np.where(limited, 1.0 / falling, 0.0)
    bound = static.copy()
    bound[:-1] = np.minimum(static[:-1], reach_zero)
    bound[-1] = 0.0
    # h_{i+1} <= bound_{i+1}: a row whose value at h = 0 is above what another
    # row reaches at bound_{i+1} never decides the minimum.
    with np.errstate(invalid="ignore"):
        ceiling = np.minimum(bound[:-1], (offset + slope * bound[1:, np.newaxis]).min(axis=1))
    rows = offset <= ceiling[:, np.newaxis]
    offsets, slopes, starts = _flatten(rows, offset, slope)

    n = len(steps)
    limits = bound.tolist()
    upper = [0.0] * (n + 1)
    high = 0.0
    for i in range(n - 1, -1, -1):
        after = high
        high = limits[i]
        for r in range(starts[i], starts[i + 1]):
            value = offsets[r] + slopes[r] * after
            if value < high:
                high = value
        upper[i] = high
    return np.array(upper)


def _forward(c: FloatArray, beta: FloatArray, upper: FloatArray, steps: FloatArray) -> FloatArray:
    """From ``x_0 = 0``, the largest path acceleration that stays controllable, stage by stage."""
    c, beta = c[:-1], beta[:-1]
    finite = np.isfinite(c)
    with np.errstate(invalid="ignore"):
        low = np.where(finite, np.minimum(c, c - beta * upper[:-1, np.newaxis]), np.inf)
        high = np.where(finite, np.maximum(c, c - beta * upper[:-1, np.newaxis]), np.inf)
    # x_i is in [0, h_i]: a row whose least value there is above another row's
    # greatest (or above (h_{i+1} - 0) / 2Δ) never decides the minimum.
    ceiling = np.minimum(high.min(axis=1), upper[1:] / steps)
    rows = finite & (low <= ceiling[:, np.newaxis])
    cs, betas, starts = _flatten(rows, c, beta)

    n = len(steps)
    reach = upper.tolist()
    step = steps.tolist()
    speed = [0.0] * (n + 1)
    x = 0.0
    for i in range(n):
        u = (reach[i + 1] - x) / step[i]
        for r in range(starts[i], starts[i + 1]):
            value = cs[r] - betas[r] * x
            if value < u:
                u = value
        x = min(max(x + step[i] * u, 0.0), reach[i + 1])
        speed[i + 1] = x
    speed[n] = 0.0
    return np.array(speed)


def _flatten(
    rows: NDArray[np.bool_], first: FloatArray, second: FloatArray
) -> tuple[list[float], list[float], list[int]]:
    """The kept entries of two ``(N, R)`` arrays in stage order, and where each stage starts."""
    starts = np.concatenate([[0], np.cumsum(rows.sum(axis=1))]).tolist()
    return first[rows].tolist(), second[rows].tolist(), starts


def _stage_terms(
    first: FloatArray, second: FloatArray, vlim: FloatArray, alim: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Per stage: each joint's ``c`` and ``β`` and the bounds on ``x`` that need no next stage.

    Joints with ``q' = 0`` get ``c = inf`` and ``β = 0`` (no bound on ``u``).
    The static bound is the least of the velocity limits, the ``x``-only
    acceleration limits and every pair of joints' acceleration bounds on ``u``.
    """
    dof = len(vlim)
    alim = np.concatenate([alim, alim])
    tangent = np.abs(first)
    moving = tangent > TANGENT_EPSILON
    with np.errstate(divide="ignore", invalid="ignore"):
        c = np.where(moving, alim / tangent, np.inf)
        beta = np.where(moving, second / np.where(moving, first, 1.0), 0.0)
        velocity = np.where(moving[:, :dof], vlim**2 / tangent[:, :dof] ** 2, np.inf).min(axis=1)
        bend = np.abs(second)
        still = np.where(~moving & (bend > 0.0), alim / bend, np.inf).min(axis=1)
        # Joint p's lower bound on u under joint q's upper one: (β_q - β_p) x <= c_p + c_q.
        spread = beta[:, np.newaxis, :] - beta[:, :, np.newaxis]
        total = c[:, :, np.newaxis] + c[:, np.newaxis, :]
        pairs = np.where(spread > 0.0, total / spread, np.inf)
    pair = pairs.reshape(len(first), -1).min(axis=1)
    return c, beta, np.minimum(np.minimum(velocity, still), pair)
