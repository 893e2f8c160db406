"""Not-a-knot cubic splines through waypoints, fitted and evaluated in numpy.

The spline is the one toppra's ``SplineInterpolator`` fits (scipy's
``CubicSpline`` with ``bc_type="not-a-knot"``: the same tridiagonal system for
the slopes, solved by the same LAPACK routine, ``?gtsv``), without the cost of
building scipy objects: ``SplineInterpolator`` builds three (the spline and its
two derivatives), and each ``CubicSpline`` spends about 0.1 ms validating its
input, which was a third of the timing of a short planner path when the spline
was refitted in every refinement round (docs/performance.md).
:class:`CubicPath` is what TOPP-RA runs on (:mod:`taskc.timing.reachability`);
it also answers toppra's geometric-path calls (``path(s, order)``,
``path_interval``, ``dof``), which the tests use to compare with toppra.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


class CubicPath:
    """The not-a-knot cubic spline through ``points`` at path parameters ``knots``.

    Attributes:
        knots: Path parameters of the waypoints, shape ``(n,)``, strictly increasing.
        points: The waypoints, shape ``(n, dof)``.
        coefficients: ``c[k, i]``, shape ``(4, n - 1, dof)``: on interval ``i``,
            ``q(s) = Σ_k c[k, i] (s - knots[i])^(3 - k)``.
    """

    def __init__(self, knots: ArrayLike, points: ArrayLike) -> None:
        """Fit the spline (at least two waypoints)."""
        self.knots = np.asarray(knots, dtype=float)
        self.points = np.atleast_2d(np.asarray(points, dtype=float))
        if len(self.knots) < 2 or len(self.knots) != len(self.points):
            raise ValueError(
                f"a spline needs as many knots as points, at least 2; got "
                f"{len(self.knots)} and {len(self.points)}"
            )
        h = np.diff(self.knots)[:, np.newaxis]
        slope = np.diff(self.points, axis=0) / h
        slopes = not_a_knot_slopes(self.knots, self.points)
        t = (slopes[:-1] + slopes[1:] - 2.0 * slope) / h
        self.coefficients = np.stack([t / h, (slope - slopes[:-1]) / h - t, slopes[:-1]])

    @property
    def dof(self) -> int:
        """Number of joints."""
        return int(self.points.shape[1])

    @property
    def path_interval(self) -> FloatArray:
        """The first and the last knot."""
        return np.array([self.knots[0], self.knots[-1]])

    @property
    def duration(self) -> float:
        """Length of the path parameter's range."""
        return float(self.knots[-1] - self.knots[0])

    @property
    def waypoints(self) -> tuple[FloatArray, FloatArray]:
        """The knots and the waypoints."""
        return self.knots, self.points

    def __call__(self, s: ArrayLike, order: int = 0) -> FloatArray:
        """Positions (``order`` 0) or their first or second derivative at ``s``.

        Returns:
            Shape ``(len(s), dof)`` for an array ``s``, ``(dof,)`` for a scalar.
        """
        if order not in (0, 1, 2):
            raise ValueError(f"order must be 0, 1 or 2, got {order}")
        scalar = np.ndim(s) == 0
        value = self.derivatives(np.atleast_1d(np.asarray(s, dtype=float)))[order]
        return value[0] if scalar else value

    def derivatives(self, s: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Positions and their first and second derivatives at ``s``, each ``(M, dof)``."""
        i = np.clip(np.searchsorted(self.knots, s, side="right") - 1, 0, len(self.knots) - 2)
        tau = (s - self.knots[i])[:, np.newaxis]
        c3, c2, c1 = self.coefficients[:, i]
        q = ((c3 * tau + c2) * tau + c1) * tau + self.points[i]
        return q, (3.0 * c3 * tau + 2.0 * c2) * tau + c1, 6.0 * c3 * tau + 2.0 * c2


def not_a_knot_slopes(knots: FloatArray, points: FloatArray) -> FloatArray:
    """The spline's first derivatives at the knots, ``(n, dof)`` (scipy's system).

    Two points give the straight line, three the parabola through them; more
    give the cubic whose third derivative is continuous at the second and the
    second-to-last knot.
    """
    from scipy.linalg import lapack  # type: ignore[import-untyped]

    n = len(knots)
    dx = np.diff(knots)
    h = dx[:, np.newaxis]
    slope = np.diff(points, axis=0) / h
    if n == 2:
        return np.vstack([slope, slope])
    if n == 3:
        a = np.array([[1.0, 1.0, 0.0], [dx[1], 2.0 * (dx[0] + dx[1]), dx[0]], [0.0, 1.0, 1.0]])
        b = np.vstack([2.0 * slope[0], 3.0 * (h[0] * slope[1] + h[1] * slope[0]), 2.0 * slope[1]])
        return np.asarray(np.linalg.solve(a, b), dtype=float)
    diagonal = np.empty(n)
    upper = np.empty(n - 1)
    lower = np.empty(n - 1)
    diagonal[1:-1] = 2.0 * (dx[:-1] + dx[1:])
    upper[1:] = dx[:-1]
    lower[:-1] = dx[1:]
    b = np.empty_like(points)
    b[1:-1] = 3.0 * (h[1:] * slope[:-1] + h[:-1] * slope[1:])
    diagonal[0] = dx[1]
    d = knots[2] - knots[0]
    upper[0] = d
    b[0] = ((dx[0] + 2.0 * d) * dx[1] * slope[0] + dx[0] ** 2 * slope[1]) / d
    diagonal[-1] = dx[-2]
    d = knots[-1] - knots[-3]
    lower[-1] = d
    b[-1] = (dx[-1] ** 2 * slope[-2] + (2.0 * d + dx[-1]) * dx[-2] * slope[-1]) / d
    _, _, _, x, info = lapack.dgtsv(lower, diagonal, upper, b)
    if info != 0:
        raise np.linalg.LinAlgError(f"spline system is singular (LAPACK dgtsv info {info})")
    return np.asarray(x, dtype=float)
