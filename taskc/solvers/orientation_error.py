"""MoveIt's orientation error: XYZ Euler angles or a rotation vector of ``R_desired⁻¹ R_current``.

MoveIt's ``kinematic_constraints::OrientationConstraint::decide`` measures how far
a link's orientation is from the desired one by the rotation between them,
``R_err = R_desired⁻¹ · R_current`` (expressed in the desired frame), written
either as

* ``xyz_euler_angles`` (MoveIt's default, ``XYZ_EULER_ANGLES``): intrinsic X-Y-Z
  Euler angles ``R_err = Rx(a) Ry(b) Rz(c)`` with ``b ∈ [-π/2, π/2]`` (MoveIt 2's
  ``calcEulerAngles``); at gimbal lock (``|b| = π/2``) the angle that remains is
  read as a rotation about z when it exceeds the z tolerance, as MoveIt does; or
* ``rotation_vector`` (``ROTATION_VECTOR``): ``θ·axis`` of ``R_err``, ``θ ∈ [0, π]``.

Each component's absolute value (angles wrapped into ``[0, π]``) is compared with
its tolerance: ``|e_x| ≤ absolute_x_axis_tolerance`` and so on, all three at once.

For projection-based planning the signed components and their derivative with
respect to the frame's angular velocity (in the frame itself) are provided too.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

Parameterization = Literal["xyz_euler_angles", "rotation_vector"]

#: ``|sin b|`` above which the XYZ Euler decomposition is at gimbal lock.
GIMBAL_LOCK = 1.0 - 1e-12

#: MoveIt adds machine epsilon to every tolerance.
EPSILON = float(np.finfo(float).eps)


def normalize_absolute_angle(angle: float) -> float:
    """``|angle|`` wrapped into ``[0, π]`` (MoveIt's ``normalizeAbsoluteAngle``)."""
    wrapped = math.fmod(abs(angle), 2.0 * math.pi)
    return min(wrapped, 2.0 * math.pi - wrapped)


def xyz_euler(rotation: FloatArray) -> tuple[FloatArray, bool]:
    """Intrinsic XYZ Euler angles ``(a, b, c)`` of ``rotation = Rx(a) Ry(b) Rz(c)``.

    Returns:
        The angles (``a, c ∈ (-π, π]``, ``b ∈ [-π/2, π/2]``) and whether the
        decomposition is regular (False at gimbal lock, where ``c`` is set to 0).
    """
    a, b, c, regular = _euler(np.asarray(rotation, dtype=float).tolist())
    return np.array([a, b, c]), regular


def _euler(r: list[list[float]]) -> tuple[float, float, float, bool]:
    s = min(1.0, max(-1.0, r[0][2]))
    b = math.asin(s)
    if abs(s) < GIMBAL_LOCK:
        return math.atan2(-r[1][2], r[2][2]), b, math.atan2(-r[0][1], r[0][0]), True
    return math.atan2(r[2][1], r[1][1]), b, 0.0, False


def orientation_error(
    rotation_error: FloatArray, parameterization: Parameterization, z_tolerance: float
) -> FloatArray:
    """MoveIt's per-axis absolute error of ``R_err = R_desired⁻¹ R_current`` (rad, ``(3,)``)."""
    return np.array(absolute_error(rotation_error, parameterization, z_tolerance))


def absolute_error(
    rotation_error: FloatArray, parameterization: Parameterization, z_tolerance: float
) -> tuple[float, float, float]:
    """:func:`orientation_error` as three floats (the planner's inner loop)."""
    r = rotation_error.tolist()
    if parameterization == "rotation_vector":
        x, y, z = _log3(r, rotation_error)
        return abs(x), abs(y), abs(z)
    a, b, c, regular = _euler(r)
    if not regular and normalize_absolute_angle(a) > z_tolerance + EPSILON:
        a, c = 0.0, a
    return normalize_absolute_angle(a), normalize_absolute_angle(b), normalize_absolute_angle(c)


def _log3(r: list[list[float]], matrix: FloatArray) -> tuple[float, float, float]:
    """The rotation vector of ``r`` (``matrix`` as nested lists), in plain floats."""
    cos = min(1.0, max(-1.0, 0.5 * (r[0][0] + r[1][1] + r[2][2] - 1.0)))
    angle = math.acos(cos)
    if angle > math.pi - 1e-3:  # the skew part vanishes near π: pinocchio's careful log
        x, y, z = pin.log3(matrix).tolist()
        return x, y, z
    k = 0.5 if angle < 1e-9 else 0.5 * angle / math.sin(angle)
    return k * (r[2][1] - r[1][2]), k * (r[0][2] - r[2][0]), k * (r[1][0] - r[0][1])


def within(error: FloatArray | tuple[float, ...], tolerances: FloatArray) -> bool:
    """MoveIt's verdict: every component strictly below its tolerance plus epsilon."""
    return all(e < t + EPSILON for e, t in zip(error, tolerances.tolist(), strict=True))


def signed_components(
    rotation_error: FloatArray, parameterization: Parameterization
) -> tuple[float, float, float]:
    """The signed error components (rotation vector, or Euler angles ``a, b, c``), as floats."""
    r = rotation_error.tolist()
    if parameterization == "rotation_vector":
        return _log3(r, rotation_error)
    a, b, c, _ = _euler(r)
    return a, b, c


def signed_error(
    rotation_error: FloatArray, parameterization: Parameterization
) -> tuple[FloatArray, FloatArray]:
    """Signed error components and ``d error / d ω`` (ω: angular velocity in the current frame).

    Used by projection; away from gimbal lock (Euler) and from ``θ = π``
    (rotation vector) both are smooth.
    """
    if parameterization == "rotation_vector":
        return (
            np.asarray(pin.log3(rotation_error), dtype=float),
            np.asarray(pin.Jlog3(rotation_error), dtype=float),
        )
    (a, b, c), _ = xyz_euler(rotation_error)
    cb = max(math.cos(b), 1e-9)
    sb, sc, cc = math.sin(b), math.sin(c), math.cos(c)
    # ω = E(b, c) · (ȧ, ḃ, ċ) for R = Rx(a) Ry(b) Rz(c), ω in the rotated frame; this is E⁻¹.
    inverse = np.array(
        [[cc / cb, -sc / cb, 0.0], [sc, cc, 0.0], [-cc * sb / cb, sc * sb / cb, 1.0]]
    )
    return np.array([a, b, c]), inverse
