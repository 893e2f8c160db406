"""Time-optimal time parameterization of joint paths with TOPP-RA on a cubic spline."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from taskc.robot.trajectory import JointTrajectory
from taskc.timing.cubic import CubicPath
from taskc.timing.limits import LIMIT_MARGIN, check_limits, limit_vector
from taskc.timing.profile import TimeProfile
from taskc.timing.reachability import fastest_speed_squared

FloatArray = NDArray[np.float64]

#: Consecutive waypoints closer than this (rad or m, any joint) are duplicates.
DUPLICATE_TOLERANCE = 1e-6

#: Default largest deviation (rad or m, any joint) of the spline from the input
#: polyline. A cubic spline through sparse vertices leaves the collision-checked
#: polyline by up to 0.25 rad (reference/deps.md); segments where it deviates
#: more than this are split (on the polyline) until it does not.
DEFAULT_PATH_TOLERANCE = 0.01

#: Dense input is first thinned (Ramer-Douglas-Peucker) to a polyline within
#: this fraction of the path tolerance of it, so that an interpolated planner
#: path of 1000 waypoints does not become 2000 TOPPRA gridpoints.
SIMPLIFY_FRACTION = 0.25

#: Rounds of segment splitting before giving up on the path tolerance.
DENSIFY_ROUNDS = 20

#: Default least number of TOPPRA gridpoints. Every waypoint is a gridpoint and
#: each waypoint interval is split at least ``MIN_SUBDIVISIONS`` times.
DEFAULT_GRIDPOINTS = 100
MIN_SUBDIVISIONS = 2

#: Samples per grid interval of the dense limit check.
CHECK_SAMPLES = 8

#: Grid intervals whose dense samples need a slow-down above this factor are
#: split in four and TOPPRA runs again (at most ``REFINE_ROUNDS`` times); what
#: remains is removed by slowing the whole trajectory down uniformly.
REFINE_THRESHOLD = 1.05
REFINE_ROUNDS = 2


@dataclass(frozen=True)
class TimingResult:
    """The outcome of :func:`time_parameterize`; a failure is a value with a comment.

    Attributes:
        success: Whether the trajectory was timed within the limits.
        trajectory: The timed trajectory (positions, times, velocities,
            accelerations); on failure, the input trajectory unchanged.
        comment: Why it failed, or a note ("no motion").
        profile: The continuous time profile, for resampling; None on failure
            and for a trajectory without motion.
        max_velocity_ratio: Largest ``|q̇| / limit`` over the dense check (the
            limits already multiplied by the scaling factor).
        max_acceleration_ratio: Largest ``|q̈| / limit`` over the dense check.
        slowdown: Factor by which the TOPPRA profile was slowed down to bring
            the dense samples within the limits (1.0: not needed).
        max_path_deviation: Bound on the distance (rad or m) of the timed path
            from the input polyline: the largest joint deviation of the spline
            from the thinned polyline (at the same path parameter) plus the
            thinning error.
        num_gridpoints: TOPPRA gridpoints of the final solve.
        compute_time_s: Wall time of the call.
    """

    success: bool
    trajectory: JointTrajectory
    comment: str = ""
    profile: TimeProfile | None = None
    max_velocity_ratio: float = 0.0
    max_acceleration_ratio: float = 0.0
    slowdown: float = 1.0
    max_path_deviation: float = 0.0
    num_gridpoints: int = 0
    compute_time_s: float = 0.0

    @property
    def duration(self) -> float:
        """Seconds (0.0 on failure or without motion)."""
        return self.trajectory.duration if self.success else 0.0

    def sample(self, times: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Positions, velocities and accelerations at ``times`` (each ``(M, dof)``).

        Raises:
            ValueError: The result is a failure.
        """
        if not self.success:
            raise ValueError(f"no timed trajectory: {self.comment}")
        t = np.asarray(times, dtype=float).reshape(-1)
        if self.profile is None:
            q = np.repeat(self.trajectory.positions[:1], len(t), axis=0)
            return q, np.zeros_like(q), np.zeros_like(q)
        return self.profile.sample(t)


def time_parameterize(
    traj: JointTrajectory,
    velocity_limits: ArrayLike,
    acceleration_limits: ArrayLike,
    velocity_scaling: float = 1.0,
    acceleration_scaling: float = 1.0,
    *,
    sample_dt: float | None = None,
    path_tolerance: float = DEFAULT_PATH_TOLERANCE,
    max_segment: float | None = None,
    min_gridpoints: int = DEFAULT_GRIDPOINTS,
) -> TimingResult:
    """Time a joint path as fast as the velocity and acceleration limits allow.

    TOPPRA (Pham & Pham, "A new approach to time-optimal path parameterization
    based on reachability analysis", IEEE T-RO 2018) on a cubic spline through
    the waypoints, starting and ending at rest:

    1. consecutive duplicate waypoints are removed (a single remaining point
       gives a zero-duration trajectory);
    2. the polyline is thinned to the waypoints where it bends (within a
       quarter of ``path_tolerance``), then segments are split until the
       spline through the waypoints stays within ``path_tolerance`` of the
       polyline (the planner checked the polyline, not the spline);
    3. TOPP-RA runs on explicit gridpoints (every waypoint, each interval split
       at least twice, ``min_gridpoints`` in all) with the limits times the
       scaling factors (:mod:`taskc.timing.reachability`: toppra's
       interpolation scheme, solved in closed form);
    4. the profile is checked densely between gridpoints, where TOPPRA does not
       enforce the limits; intervals that overshoot are refined and solved
       again, and the rest is removed by slowing down uniformly;
    5. the result is sampled at the waypoints (or every ``sample_dt``) and
       checked with :func:`~taskc.timing.limits.check_limits` at
       :data:`~taskc.timing.limits.LIMIT_MARGIN`.

    Args:
        traj: The path; its times, if any, are ignored.
        velocity_limits: rad/s (m/s) per joint, or one value for all.
        acceleration_limits: rad/s² (m/s²) per joint, or one value for all.
        velocity_scaling: Factor in (0, 1] on the velocity limits (MoveIt's
            ``max_velocity_scaling_factor``).
        acceleration_scaling: Factor in (0, 1] on the acceleration limits.
        sample_dt: If given, sample the output uniformly with at most this
            step (s); otherwise at the spline's waypoints (the input's corners
            and the points added near them).
        path_tolerance: Largest joint deviation (rad or m) of the spline from
            the input polyline, checked at several points per segment.
        max_segment: If given, first split the polyline evenly so that no joint
            steps more than this between waypoints (rad or m).
        min_gridpoints: Least number of TOPPRA gridpoints.

    Returns:
        The timed trajectory, or a failure with a comment (e.g. a joint that
        must move but has a zero limit, or TOPPRA finding no profile).

    Raises:
        ValueError: Malformed input: non-finite positions, wrong limit shapes,
            negative limits, scaling outside (0, 1], non-positive step sizes.
    """
    t_call = time.perf_counter()
    dof = len(traj.joint_names)
    for name, factor in (("velocity", velocity_scaling), ("acceleration", acceleration_scaling)):
        if not 0.0 < factor <= 1.0:
            raise ValueError(f"{name} scaling must be in (0, 1], got {factor}")
    for name, step in (
        ("path_tolerance", path_tolerance),
        ("max_segment", max_segment),
        ("sample_dt", sample_dt),
    ):
        if step is not None and not step > 0:
            raise ValueError(f"{name} must be positive, got {step}")
    vmax = limit_vector(velocity_limits, dof, "velocity") * velocity_scaling
    amax = limit_vector(acceleration_limits, dof, "acceleration") * acceleration_scaling
    if not np.all(np.isfinite(traj.positions)):
        raise ValueError("trajectory positions are not finite")

    def failure(comment: str) -> TimingResult:
        return TimingResult(False, traj, comment, compute_time_s=time.perf_counter() - t_call)

    waypoints = remove_duplicates(traj.positions)
    if len(waypoints) == 1:
        note = "single waypoint" if traj.num_points == 1 else "no motion: all waypoints coincide"
        still = JointTrajectory(
            traj.joint_names,
            waypoints,
            np.zeros(1),
            np.zeros((1, dof)),
            np.zeros((1, dof)),
        )
        return TimingResult(True, still, note, compute_time_s=time.perf_counter() - t_call)

    moving = np.ptp(waypoints, axis=0) > DUPLICATE_TOLERANCE
    for j in np.flatnonzero(moving & ((vmax <= 0) | (amax <= 0))):
        return failure(
            f"joint '{traj.joint_names[j]}' moves {np.ptp(waypoints[:, j]):.4g} but its "
            f"{'velocity' if vmax[j] <= 0 else 'acceleration'} limit is 0"
        )
    # Joints that do not move constrain nothing; keep TOPPRA's constraints regular.
    vlim = np.where(moving, vmax, 1.0)
    alim = np.where(moving, amax, 1.0)

    # Thin dense input first (the spline needs knots only where the path bends),
    # then split where the spline strays; both errors together stay in tolerance.
    corners, thinning_error = thin_polyline(waypoints, SIMPLIFY_FRACTION * path_tolerance)
    if max_segment is not None:
        corners = densify_polyline(corners, max_segment)
    dense, knots, spline = _fit_spline(corners, path_tolerance - thinning_error)

    grid = initial_gridpoints(knots, min_gridpoints)
    profile: TimeProfile | None = None
    need = np.zeros(0)
    for round_ in range(REFINE_ROUNDS + 1):
        try:
            speed_squared = _solve(spline, grid, vlim, alim)
        except (ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
            return failure(f"TOPPRA failed: {exc}")
        if speed_squared is None:
            return failure(
                f"TOPPRA found no feasible time parameterization on {len(grid)} gridpoints"
            )
        profile = TimeProfile(spline.derivatives, grid, speed_squared)
        s_check, k_check = profile.dense_samples(CHECK_SAMPLES)
        q_check, qd_check, qdd_check = profile.at_path(s_check, k_check)
        need = _slowdown_per_interval(qd_check, qdd_check, vlim, alim, moving)
        bad = need > REFINE_THRESHOLD
        if not bad.any() or round_ == REFINE_ROUNDS:
            break
        grid = refine_gridpoints(grid, bad)
    assert profile is not None
    slowdown = max(1.0, float(need.max()))
    if slowdown > 1.0:
        profile = profile.slowed(slowdown * (1.0 + 1e-9))
        q_check, qd_check, qdd_check = profile.at_path(s_check, k_check)
    velocity_ratio = _ratio(qd_check, vlim, moving)
    acceleration_ratio = _ratio(qdd_check, alim, moving)
    deviation = float(np.abs(q_check - _polyline_at(dense, knots, s_check)).max()) + thinning_error

    timed = _sample_output(traj.joint_names, profile, dense, knots, sample_dt)
    problems = check_limits(timed, vmax, amax, LIMIT_MARGIN)
    if problems:
        return failure("timed trajectory breaks the limits: " + "; ".join(problems))
    return TimingResult(
        True,
        timed,
        "",
        profile,
        velocity_ratio,
        acceleration_ratio,
        slowdown,
        deviation,
        len(grid),
        time.perf_counter() - t_call,
    )


def remove_duplicates(positions: ArrayLike, tolerance: float = DUPLICATE_TOLERANCE) -> FloatArray:
    """Drop waypoints within ``tolerance`` (any joint) of the previous kept one.

    The first and the last waypoint are always kept exactly (the last replaces
    the kept point it duplicates), so a trajectory still joins its neighbours.
    """
    q = np.atleast_2d(np.asarray(positions, dtype=float))
    kept = [q[0]]
    for point in q[1:]:
        if np.abs(point - kept[-1]).max() > tolerance:
            kept.append(point)
    if len(kept) > 1:
        kept[-1] = q[-1]
        if len(kept) > 2 and np.abs(kept[-1] - kept[-2]).max() <= tolerance:
            del kept[-2]
    return np.array(kept)


def thin_polyline(points: FloatArray, tolerance: float) -> tuple[FloatArray, float]:
    """Ramer-Douglas-Peucker: keep the waypoints needed to stay within ``tolerance``.

    Returns:
        The kept waypoints (first and last included) and the largest Euclidean
        distance of a dropped waypoint from the kept polyline.
    """
    n = len(points)
    keep = np.zeros(n, dtype=bool)
    keep[[0, -1]] = True
    error = 0.0
    stack = [(0, n - 1)]
    while stack:
        i, j = stack.pop()
        if j <= i + 1:
            continue
        chord = points[j] - points[i]
        inner = points[i + 1 : j] - points[i]
        t = np.clip(inner @ chord / max(float(chord @ chord), 1e-300), 0.0, 1.0)
        distance = np.linalg.norm(inner - t[:, np.newaxis] * chord, axis=1)
        k = int(np.argmax(distance))
        if distance[k] > tolerance:
            keep[i + 1 + k] = True
            stack += [(i, i + 1 + k), (i + 1 + k, j)]
        else:
            error = max(error, float(distance[k]))
    return points[keep], error


def densify_polyline(waypoints: FloatArray, max_segment: float) -> FloatArray:
    """Split every segment evenly so that no joint steps more than ``max_segment``."""
    spans = np.abs(np.diff(waypoints, axis=0)).max(axis=1)
    counts = np.maximum(1, np.ceil(spans / max_segment - 1e-9)).astype(int)
    pieces = [
        a + (b - a) * (np.arange(n)[:, np.newaxis] / n)
        for a, b, n in zip(waypoints[:-1], waypoints[1:], counts, strict=True)
    ]
    return np.vstack([*pieces, waypoints[-1:]])


def _fit_spline(
    waypoints: FloatArray, tolerance: float
) -> tuple[FloatArray, FloatArray, CubicPath]:
    """A cubic spline through the waypoints, split where it strays from the polyline.

    Returns:
        The waypoints the spline passes through, their path parameters (chord
        length) and the spline (toppra's ``SplineInterpolator``'s, in numpy).
    """
    points = waypoints
    fractions = np.linspace(0.0, 1.0, 2 * CHECK_SAMPLES + 1)[1:-1]
    for round_ in range(DENSIFY_ROUNDS + 1):
        knots = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
        spline = CubicPath(knots, points)
        # Spline minus polyline at the fractions of every interval: (intervals, F, dof).
        c3, c2, c1 = spline.coefficients[:, :, np.newaxis]
        tau = np.diff(knots)[:, np.newaxis, np.newaxis] * fractions[:, np.newaxis]
        chord = np.diff(points, axis=0)[:, np.newaxis] * fractions[:, np.newaxis]
        deviation = np.abs(((c3 * tau + c2) * tau + c1) * tau - chord)
        split = deviation.max(axis=(1, 2)) > tolerance
        if not split.any() or round_ == DENSIFY_ROUNDS:
            break
        middles = 0.5 * (points[:-1][split] + points[1:][split])
        order = np.concatenate([np.arange(len(points)), np.flatnonzero(split) + 0.5])
        points = np.vstack([points, middles])[np.argsort(order, kind="stable")]
    return points, knots, spline


def initial_gridpoints(knots: FloatArray, min_gridpoints: int) -> FloatArray:
    """Every knot, each knot interval split evenly, at least ``min_gridpoints`` in all."""
    intervals = len(knots) - 1
    per = max(MIN_SUBDIVISIONS, int(np.ceil((min_gridpoints - 1) / intervals)))
    fractions = np.arange(per) / per
    inner = (knots[:-1, np.newaxis] + np.diff(knots)[:, np.newaxis] * fractions).ravel()
    return np.concatenate([inner, knots[-1:]])


def refine_gridpoints(grid: FloatArray, intervals: NDArray[np.bool_]) -> FloatArray:
    """Split the marked grid intervals into four."""
    extra = [
        grid[k] + (grid[k + 1] - grid[k]) * np.array([0.25, 0.5, 0.75])
        for k in np.flatnonzero(intervals)
    ]
    return np.sort(np.concatenate([grid, *extra]))


def _solve(
    spline: CubicPath, grid: FloatArray, vlim: FloatArray, alim: FloatArray
) -> FloatArray | None:
    """TOPP-RA's squared path speeds at the gridpoints, at rest at both ends; None if infeasible."""
    _, first, second = spline.derivatives(grid)
    speed_squared = fastest_speed_squared(grid, first, second, vlim, alim)
    # A stop at one gridpoint is a valid (if slow) profile; two in a row never end.
    stopped = speed_squared <= 0.0
    if not np.all(np.isfinite(speed_squared)) or np.any(stopped[:-1] & stopped[1:]):
        return None
    return speed_squared


def _slowdown_per_interval(
    qd: FloatArray,
    qdd: FloatArray,
    vlim: FloatArray,
    alim: FloatArray,
    moving: NDArray[np.bool_],
) -> FloatArray:
    """Per grid interval, the uniform slow-down that brings its dense samples within limits.

    ``qd`` and ``qdd`` are the profile's velocities and accelerations at its
    :meth:`~taskc.timing.profile.TimeProfile.dense_samples` (``CHECK_SAMPLES``).
    """
    v = (np.abs(qd[:, moving]) / vlim[moving]).max(axis=1)
    a = (np.abs(qdd[:, moving]) / alim[moving]).max(axis=1)
    need = np.maximum(v, np.sqrt(a))
    return np.asarray(need.reshape(-1, CHECK_SAMPLES + 1).max(axis=1), dtype=float)


def _ratio(values: FloatArray, limits: FloatArray, moving: NDArray[np.bool_]) -> float:
    return float((np.abs(values[:, moving]) / limits[moving]).max())


def _polyline_at(points: FloatArray, knots: FloatArray, s: FloatArray) -> FloatArray:
    i = np.clip(np.searchsorted(knots, s, side="right") - 1, 0, len(knots) - 2)
    frac = ((s - knots[i]) / (knots[i + 1] - knots[i]))[:, np.newaxis]
    return np.asarray(points[i] + (points[i + 1] - points[i]) * frac, dtype=float)


def _sample_output(
    joint_names: tuple[str, ...],
    profile: TimeProfile,
    dense: FloatArray,
    knots: FloatArray,
    sample_dt: float | None,
) -> JointTrajectory:
    """Sample at the waypoints (exact positions) or uniformly every ``sample_dt`` at most."""
    grid = profile.gridpoints
    if sample_dt is None:
        index = np.searchsorted(grid, knots)
        times = profile.times[index]
        _, qd, qdd = profile.at_path(knots, np.minimum(index, len(grid) - 2))
        q = dense.copy()
    else:
        count = max(1, int(np.ceil(profile.duration / sample_dt - 1e-9)))
        times = np.linspace(0.0, profile.duration, count + 1)
        q, qd, qdd = profile.sample(times)
        q[0], q[-1] = dense[0], dense[-1]
    qd[0] = 0.0
    qd[-1] = 0.0
    return JointTrajectory(joint_names, q, times, qd, qdd)


def preload() -> None:
    """Import what the first timing needs (scipy's LAPACK, ~0.2 s) now rather than then.

    The compiler calls this while it builds a task, so that the time goes to
    setting up, not to the first planned motion (and so not to the task's
    planning time).
    """
    from scipy.linalg import lapack  # type: ignore[import-untyped]  # noqa: F401
