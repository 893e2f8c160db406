"""A time-parameterized path: constant path acceleration between gridpoints."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]

#: ``path(s)``: positions and their first and second derivatives with respect
#: to the path parameter at ``s``, each of shape ``(len(s), dof)``.
GeometricPath = Callable[[FloatArray], tuple[FloatArray, FloatArray, FloatArray]]


class TimeProfile:
    """``q(t) = path(s(t))`` where ``s`` has constant acceleration on each grid interval.

    This is what TOPPRA's ``ParametrizeConstAccel`` produces: the squared path
    speed ``x = ṡ²`` is given at the gridpoints ``s_k`` and varies linearly in
    ``s`` in between (``x(s) = x_k + 2 u_k (s - s_k)``), so on interval ``k``:

    * joint velocity ``q̇ = q'(s) √x``,
    * joint acceleration ``q̈ = q''(s) x + q'(s) u_k``,
    * duration ``2 Δs_k / (√x_k + √x_{k+1})``.

    Attributes:
        gridpoints: ``s_k``, shape ``(K + 1,)``, strictly increasing.
        speed_squared: ``x_k``, shape ``(K + 1,)``, non-negative.
        path_acceleration: ``u_k``, shape ``(K,)``.
        times: Time at each gridpoint, shape ``(K + 1,)``; ``times[0] == 0``.
    """

    def __init__(self, path: GeometricPath, gridpoints: ArrayLike, speed_squared: ArrayLike):
        self._path = path
        self.gridpoints = np.asarray(gridpoints, dtype=float)
        self.speed_squared = np.maximum(np.asarray(speed_squared, dtype=float), 0.0)
        ds = np.diff(self.gridpoints)
        self.path_acceleration = np.diff(self.speed_squared) / (2.0 * ds)
        root = np.sqrt(self.speed_squared)
        self.times = np.concatenate([[0.0], np.cumsum(2.0 * ds / (root[:-1] + root[1:]))])

    @property
    def duration(self) -> float:
        """Seconds from start to end."""
        return float(self.times[-1])

    def slowed(self, factor: float) -> TimeProfile:
        """The same path ``factor`` times slower (velocity / factor, acceleration / factor²)."""
        return TimeProfile(self._path, self.gridpoints, self.speed_squared / factor**2)

    def at_path(
        self, s: ArrayLike, interval: ArrayLike | None = None
    ) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Positions, velocities and accelerations at path parameters ``s``.

        Args:
            s: Path parameters, shape ``(M,)``, within the grid.
            interval: The grid interval each ``s`` belongs to (for the one-sided
                acceleration at a gridpoint); found by search when None.

        Returns:
            ``q, q̇, q̈``, each ``(M, dof)``.
        """
        s = np.asarray(s, dtype=float)
        k = self._interval_of_s(s) if interval is None else np.asarray(interval, dtype=int)
        # x is linear in s on the interval; interpolate so that x is exact at gridpoints.
        f = (s - self.gridpoints[k]) / (self.gridpoints[k + 1] - self.gridpoints[k])
        x = np.maximum((1.0 - f) * self.speed_squared[k] + f * self.speed_squared[k + 1], 0.0)
        q, dq, ddq = self._path(s)
        qd = dq * np.sqrt(x)[:, np.newaxis]
        qdd = ddq * x[:, np.newaxis] + dq * self.path_acceleration[k][:, np.newaxis]
        return q, qd, qdd

    def sample(self, t: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Positions, velocities and accelerations at times ``t`` (clipped to the duration)."""
        when = np.clip(np.asarray(t, dtype=float), 0.0, self.duration)
        k = np.clip(np.searchsorted(self.times, when, side="right") - 1, 0, len(self.times) - 2)
        tau = when - self.times[k]
        s = (
            self.gridpoints[k]
            + np.sqrt(self.speed_squared[k]) * tau
            + 0.5 * self.path_acceleration[k] * tau**2
        )
        s = np.clip(s, self.gridpoints[k], self.gridpoints[k + 1])
        s = np.where(when >= self.duration, self.gridpoints[-1], s)
        return self.at_path(s, k)

    def dense_samples(self, per_interval: int) -> tuple[FloatArray, NDArray[np.int64]]:
        """Path parameters evenly spread over every grid interval, endpoints included.

        Returns:
            ``s`` of shape ``(K * (per_interval + 1),)`` and the interval of each.
        """
        fractions = np.linspace(0.0, 1.0, per_interval + 1)
        start = self.gridpoints[:-1, np.newaxis]
        s = (start + np.diff(self.gridpoints)[:, np.newaxis] * fractions).ravel()
        k = np.repeat(np.arange(len(self.gridpoints) - 1), per_interval + 1)
        return s, k

    def _interval_of_s(self, s: FloatArray) -> NDArray[np.int64]:
        k = np.searchsorted(self.gridpoints, s, side="right") - 1
        return np.clip(k, 0, len(self.gridpoints) - 2)
