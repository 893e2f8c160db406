"""TOPP-RA in closed form against toppra's own solver and an independent linear-program version."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.optimize import linprog

from taskc.timing.cubic import CubicPath
from taskc.timing.reachability import fastest_speed_squared
from taskc.timing.toppra_timing import initial_gridpoints


@st.composite
def spline_problems(draw, gridpoints: int = 100):
    """A cubic spline through random waypoints, a grid on it and random joint limits."""
    dof = draw(st.integers(1, 7))
    count = draw(st.integers(2, 8))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    points = np.cumsum(rng.uniform(-1.0, 1.0, (count, dof)) * rng.uniform(0.05, 1.0), axis=0)
    if dof > 1 and draw(st.booleans()):
        points[:, rng.integers(dof)] = 0.3  # a joint that does not move
    knots = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    spline = CubicPath(knots, points)
    grid = initial_gridpoints(knots, gridpoints)
    _, first, second = spline.derivatives(grid)
    vlim = rng.uniform(0.3, 3.0, dof)
    alim = rng.uniform(1.0, 20.0, dof)
    return spline, grid, first, second, vlim, alim


def stage_rows(first, second, alim, grid, i):
    """``A [u, x] <= b`` for stage i in toppra's interpolation scheme (without the next set)."""
    step = 2.0 * (grid[i + 1] - grid[i])
    a_rows = [first[i], first[i + 1] + step * second[i + 1]]
    b_rows = [second[i], second[i + 1]]
    matrix, bound = [], []
    for a, b in zip(a_rows, b_rows, strict=True):
        for sign in (1.0, -1.0):
            matrix += [[sign * aj, sign * bj] for aj, bj in zip(a, b, strict=True)]
            bound += list(alim)
    return matrix, bound, step


def velocity_bound(first, vlim, i):
    tangent = np.abs(first[i])
    ratio = np.divide(vlim**2, tangent**2, out=np.full_like(vlim, np.inf), where=tangent > 0)
    return float(ratio.min())


def reference_speeds(grid, first, second, vlim, alim):
    """TOPP-RA with a general LP solver (HiGHS): controllable sets backwards, greedy forwards."""
    n = len(grid) - 1
    upper = np.zeros(n + 1)
    for i in range(n - 1, -1, -1):
        matrix, bound, step = stage_rows(first, second, alim, grid, i)
        matrix += [[step, 1.0], [-step, -1.0]]
        bound += [upper[i + 1], 0.0]
        result = linprog(
            [0.0, -1.0],
            A_ub=matrix,
            b_ub=bound,
            bounds=[(None, None), (0.0, velocity_bound(first, vlim, i))],
            method="highs",
        )
        assert result.status == 0, result.message
        upper[i] = result.x[1]
    x = np.zeros(n + 1)
    for i in range(n):
        matrix, bound, step = stage_rows(first, second, alim, grid, i)
        matrix += [[step, 1.0], [-step, -1.0]]
        bound += [upper[i + 1], 0.0]
        # x_i is fixed: the largest u under the stage's rows and 0 <= x_i + 2Δu <= h_{i+1}.
        result = linprog(
            [-1.0, 0.0],
            A_ub=matrix,
            b_ub=bound,
            bounds=[(None, None), (x[i], x[i])],
            method="highs",
        )
        assert result.status == 0, result.message
        x[i + 1] = min(max(x[i] + step * result.x[0], 0.0), upper[i + 1])
    x[n] = 0.0
    return x, upper


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(spline_problems(gridpoints=30))
def test_the_speeds_are_those_of_topp_ra_solved_by_a_linear_program_solver(problem):
    _, grid, first, second, vlim, alim = problem
    expected, _ = reference_speeds(grid, first, second, vlim, alim)
    speeds = fastest_speed_squared(grid, first, second, vlim, alim)
    assert speeds == pytest.approx(expected, rel=1e-6, abs=1e-7 * max(1.0, expected.max()))


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(spline_problems())
def test_the_speeds_agree_with_toppra(problem):
    import toppra.algorithm
    import toppra.constraint

    spline, grid, first, second, vlim, alim = problem
    moving = np.ptp(spline.points, axis=0) > 1e-9
    vlim, alim = np.where(moving, vlim, 1.0), np.where(moving, alim, 1.0)
    constraints = [
        toppra.constraint.JointVelocityConstraint(vlim),
        toppra.constraint.JointAccelerationConstraint(alim),
    ]
    instance = toppra.algorithm.TOPPRA(constraints, spline, gridpoints=grid)
    _, sd, _ = instance.compute_parameterization(0.0, 0.0)
    speeds = fastest_speed_squared(grid, first, second, vlim, alim)
    # toppra's solver stops within its own tolerances (seen: up to 6e-6 of the peak).
    assert speeds == pytest.approx(np.asarray(sd) ** 2, abs=1e-4 * float(np.max(sd) ** 2))


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(spline_problems())
def test_every_stage_is_within_the_limits_at_both_of_its_gridpoints(problem):
    _, grid, first, second, vlim, alim = problem
    x = fastest_speed_squared(grid, first, second, vlim, alim)
    assert x[0] == 0.0 and x[-1] == 0.0 and np.all(x >= 0.0)
    u = np.diff(x) / (2.0 * np.diff(grid))
    assert np.all(np.abs(first) * np.sqrt(x)[:, np.newaxis] <= vlim * (1 + 1e-9))
    here = first[:-1] * u[:, np.newaxis] + second[:-1] * x[:-1, np.newaxis]
    there = first[1:] * u[:, np.newaxis] + second[1:] * x[1:, np.newaxis]
    assert np.all(np.abs(here) <= alim * (1 + 1e-9) + 1e-12)
    assert np.all(np.abs(there) <= alim * (1 + 1e-9) + 1e-12)


def test_a_straight_line_accelerates_cruises_and_brakes_at_the_limits():
    # q(s) = s on [0, 1]: x = min(v², 2 a s, 2 a (1 - s)) at every gridpoint.
    grid = np.linspace(0.0, 1.0, 101)
    ones, zeros = np.ones((101, 1)), np.zeros((101, 1))
    x = fastest_speed_squared(grid, ones, zeros, np.array([1.0]), np.array([4.0]))
    assert x == pytest.approx(np.minimum(1.0, np.minimum(8.0 * grid, 8.0 * (1.0 - grid))))


def test_a_joint_that_does_not_move_changes_nothing():
    rng = np.random.default_rng(3)
    points = np.cumsum(rng.uniform(-1, 1, (5, 3)), axis=0)
    knots = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    grid = initial_gridpoints(knots, 100)
    _, first, second = CubicPath(knots, points).derivatives(grid)
    vlim, alim = np.array([1.0, 2.0, 1.5]), np.array([5.0, 8.0, 3.0])
    alone = fastest_speed_squared(grid, first, second, vlim, alim)
    padded = fastest_speed_squared(
        grid,
        np.hstack([first, np.zeros((len(grid), 1))]),
        np.hstack([second, np.zeros((len(grid), 1))]),
        np.append(vlim, 0.1),
        np.append(alim, 0.1),
    )
    assert np.array_equal(alone, padded)
