"""The time-optimal trapezoidal velocity profile of a rest-to-rest motion (Pilz's profile).

A path parameter ``s`` goes from 0 to 1: it accelerates at ``a`` until it
reaches the speed ``v``, cruises, and decelerates at ``a`` to rest; when the
distance is too short to reach ``v``, the profile is a triangle (accelerate
for half the time, decelerate for the other half). Under the bounds
``|ṡ| ≤ v`` and ``|s̈| ≤ a`` no profile arrives sooner (bang-bang control).

A synchronized multi-axis motion ``q(t) = q0 + s(t)·Δq`` keeps joint ``j``
within its limits when ``v ≤ vmax_j / |Δq_j|`` and ``a ≤ amax_j / |Δq_j|``:
:func:`synchronized` takes the smallest of these, so every joint starts and
stops at the same time, and the joint that needs longest sets the duration.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

__all__ = ["Trapezoid", "synchronized"]


@dataclass(frozen=True)
class Trapezoid:
    """A rest-to-rest profile of ``s`` from 0 to 1.

    Attributes:
        v: The cruise speed reached (1/s; the peak of a triangle).
        a: The acceleration and deceleration (1/s²).
        t_acc: Duration of the acceleration (and of the deceleration) phase, s.
        t_const: Duration of the cruise phase, s (0 for a triangle).
    """

    v: float
    a: float
    t_acc: float
    t_const: float

    @classmethod
    def time_optimal(cls, v_max: float, a_max: float) -> Trapezoid:
        """The fastest profile with ``ṡ ≤ v_max`` and ``s̈ ≤ a_max`` (both positive)."""
        if not (v_max > 0 and a_max > 0):
            raise ValueError(f"speed and acceleration must be positive, got {v_max}, {a_max}")
        if v_max * v_max / a_max >= 1.0:  # the speed is not reached: a triangle
            t_acc = math.sqrt(1.0 / a_max)
            return cls(a_max * t_acc, a_max, t_acc, 0.0)
        t_acc = v_max / a_max
        return cls(v_max, a_max, t_acc, (1.0 - v_max * t_acc) / v_max)

    @property
    def duration(self) -> float:
        """Total time, s."""
        return 2.0 * self.t_acc + self.t_const

    @property
    def switch_times(self) -> tuple[float, ...]:
        """The times where the acceleration changes: 0, end of acceleration, ..., the end."""
        return (0.0, self.t_acc, self.t_acc + self.t_const, self.duration)

    def sample(self, t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """``s``, ``ṡ`` and ``s̈`` at times ``t`` (clipped to the profile's duration).

        The acceleration at a switch time is that of the phase that begins there
        (0 at the end).
        """
        t = np.clip(np.asarray(t, dtype=float), 0.0, self.duration)
        t1, t2, end = self.t_acc, self.t_acc + self.t_const, self.duration
        a, v = self.a, self.v
        rising, cruising = t < t1, (t >= t1) & (t < t2)
        late = end - t
        s_rise, s_cruise, s_fall = (
            0.5 * a * t * t,
            0.5 * a * t1 * t1 + v * (t - t1),
            1.0 - 0.5 * a * late**2,
        )
        s = np.where(rising, s_rise, np.where(cruising, s_cruise, s_fall))
        sd = np.where(rising, a * t, np.where(cruising, v, a * late))
        sdd = np.where(rising, a, np.where(cruising, 0.0, -a))
        sdd = np.where(t >= end, 0.0, sdd)
        return s, sd, sdd

    def times(self, max_dt: float) -> FloatArray:
        """Sample times at most ``max_dt`` apart, every switch time included."""
        out = [np.zeros(1)]
        for start, stop in zip(self.switch_times, self.switch_times[1:], strict=False):
            if stop - start <= 0.0:
                continue
            n = max(1, math.ceil((stop - start) / max_dt - 1e-9))
            out.append(start + (stop - start) * np.arange(1, n + 1) / n)
        return np.concatenate(out)


def synchronized(distance: FloatArray, v_max: FloatArray, a_max: FloatArray) -> Trapezoid | None:
    """The fastest common profile of joints moving ``distance`` under their limits.

    Args:
        distance: Each joint's motion ``|Δq|`` (rad or m).
        v_max: Each joint's velocity limit.
        a_max: Each joint's acceleration limit.

    Returns:
        The profile of ``s``, or None when no joint moves.
    """
    d = np.abs(np.asarray(distance, dtype=float))
    moving = d > 0.0
    if not np.any(moving):
        return None
    v = float(np.min(np.asarray(v_max, dtype=float)[moving] / d[moving]))
    a = float(np.min(np.asarray(a_max, dtype=float)[moving] / d[moving]))
    return Trapezoid.time_optimal(v, a)
