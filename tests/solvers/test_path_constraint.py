import numpy as np
import pytest

from taskc.solvers.ompl_backend import plan_joint_path
from taskc.solvers.path_constraint import PathConstraint

# A point on the unit sphere; a band around the equator blocks it except a gap.
SPHERE = PathConstraint(
    function=lambda x: [np.linalg.norm(x) - 1.0],
    jacobian=lambda x: (x / np.linalg.norm(x))[np.newaxis, :],
    codim=1,
    delta=0.05,
)


def sphere_valid(x: np.ndarray) -> bool:
    in_band = -0.1 < x[2] < 0.1
    in_gap = -0.1 < x[0] < 0.1 and x[1] > 0
    return not in_band or in_gap


def plan_on_sphere(**kwargs):
    return plan_joint_path(
        [0.0, 0.0, -1.0],
        [[0.0, 0.0, 1.0]],
        [-2.0] * 3,
        [2.0] * 3,
        sphere_valid,
        constraint=SPHERE,
        timeout_s=5.0,
        **kwargs,
    )


@pytest.mark.parametrize("method", ["shortcut", "full"])
def test_point_on_a_sphere_passes_through_the_gap(method):
    result = plan_on_sphere(seed=1, simplify_method=method)
    assert result.success, result.comment
    radii = np.linalg.norm(result.path, axis=1)
    assert np.abs(radii - 1.0).max() <= 1e-3
    assert result.stats.max_constraint_residual <= 1e-3
    assert all(sphere_valid(x) for x in result.path)
    crossing = result.path[np.abs(result.path[:, 2]) < 0.1]
    assert len(crossing) and np.all(np.abs(crossing[:, 0]) < 0.1)
    assert result.stats.constraint_calls > 0


def test_constrained_planning_is_reproducible():
    assert np.array_equal(plan_on_sphere(seed=3).path, plan_on_sphere(seed=3).path)


def test_start_off_the_manifold_is_a_failure():
    result = plan_joint_path(
        [0.0, 0.0, -0.9], [[0.0, 0.0, 1.0]], [-2.0] * 3, [2.0] * 3, sphere_valid, constraint=SPHERE
    )
    assert not result.success
    assert result.comment.startswith("start state violates the path constraint (residual 0.1")


# A planar 3-link arm (unit links) whose tip stays on the line y = 1.2 while
# the joints move from one configuration on the line to another.
def tip(q: np.ndarray) -> np.ndarray:
    angles = np.cumsum(q)
    return np.array([np.cos(angles).sum(), np.sin(angles).sum()])


def tip_jacobian(q: np.ndarray) -> np.ndarray:
    angles = np.cumsum(q)
    # d tip / d q_i sums over links i..2
    dx = -np.cumsum(np.sin(angles)[::-1])[::-1]
    dy = np.cumsum(np.cos(angles)[::-1])[::-1]
    return np.vstack([dx, dy])


TIP_ON_LINE = PathConstraint(
    function=lambda q: [tip(q)[1] - 1.2],
    jacobian=lambda q: tip_jacobian(q)[1:2],
    codim=1,
    delta=0.05,
)


def test_tip_jacobian_matches_finite_differences():
    q = np.array([0.3, -0.7, 1.1])
    eps = 1e-6
    numeric = np.column_stack(
        [(tip(q + eps * e) - tip(q - eps * e)) / (2 * eps) for e in np.eye(3)]
    )
    assert tip_jacobian(q) == pytest.approx(numeric, abs=1e-8)


def on_line(x_tip: float) -> np.ndarray:
    """A configuration with the tip at (x_tip, 1.2), by Gauss-Newton, angles wrapped."""
    q = np.array([1.0, 0.6, 0.6])
    for _ in range(50):
        error = tip(q) - np.array([x_tip, 1.2])
        q = q - np.linalg.pinv(tip_jacobian(q)) @ error
    return (q + np.pi) % (2 * np.pi) - np.pi


def test_planar_arm_tip_stays_on_a_line():
    start, goal = on_line(1.5), on_line(-0.5)
    lower, upper = [-np.pi] * 3, [np.pi] * 3
    result = plan_joint_path(
        start,
        [goal],
        lower,
        upper,
        lambda q: True,
        constraint=TIP_ON_LINE,
        seed=2,
        timeout_s=5.0,
        interpolate_max_step=0.02,
    )
    assert result.success, result.comment
    heights = np.array([tip(q)[1] for q in result.path])
    # OMPL's states are on the line within 1e-4; linear interpolation between
    # geodesic states at most 0.05 apart stays within about 1e-3.
    assert np.abs(heights - 1.2).max() <= 2e-3
    assert np.allclose(result.path[0], start) and np.allclose(result.path[-1], goal)
