import itertools
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from taskc.robot.trajectory import JointTrajectory
from taskc.timing import LIMIT_MARGIN, TimingResult, check_limits, time_parameterize
from taskc.timing.toppra_timing import DEFAULT_PATH_TOLERANCE, remove_duplicates

VEL = np.array([2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61])
ACC = np.array([15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0])


def names(dof: int) -> tuple[str, ...]:
    return tuple(f"j{i}" for i in range(dof))


def timed(positions, vel=VEL, acc=ACC, **kwargs) -> TimingResult:
    positions = np.asarray(positions, dtype=float)
    dof = positions.shape[1]
    return time_parameterize(JointTrajectory(names(dof), positions), vel[:dof], acc[:dof], **kwargs)


def distance_to_polyline(points: np.ndarray, polyline: np.ndarray) -> np.ndarray:
    """Euclidean distance of each point to the nearest segment of the polyline."""
    a, b = polyline[:-1], polyline[1:]
    ab = b - a
    length2 = np.maximum((ab**2).sum(axis=1), 1e-300)
    t = np.clip(((points[:, None, :] - a) * ab).sum(axis=2) / length2, 0.0, 1.0)
    nearest = a + t[:, :, None] * ab
    return np.linalg.norm(points[:, None, :] - nearest, axis=2).min(axis=1)


def assert_physical(result: TimingResult, positions: np.ndarray, vel, acc) -> float:
    """Limits after dense resampling, rest at both ends, monotonic time, on the path.

    Returns the largest distance of the resampled trajectory to the input polyline.
    """
    assert result.success, result.comment
    traj = result.trajectory
    assert traj.is_timed and traj.times[0] == 0.0
    assert np.all(np.diff(traj.times) > 0)
    assert check_limits(traj, vel, acc, LIMIT_MARGIN) == []
    assert np.array_equal(traj.positions[0], positions[0])
    assert np.array_equal(traj.positions[-1], positions[-1])
    assert np.all(traj.velocities[0] == 0) and np.all(traj.velocities[-1] == 0)
    t = np.linspace(0.0, result.duration, 2001)
    q, qd, qdd = result.sample(t)
    assert np.all(np.abs(qd) <= np.asarray(vel) * (1 + LIMIT_MARGIN))
    assert np.all(np.abs(qdd) <= np.asarray(acc) * (1 + LIMIT_MARGIN))
    assert np.abs(qd[0]).max() < 1e-9 and np.abs(qd[-1]).max() < 1e-9
    deviation = distance_to_polyline(q, positions).max()
    assert deviation <= 1.5 * DEFAULT_PATH_TOLERANCE * np.sqrt(positions.shape[1])
    return float(deviation)


@st.composite
def random_paths(draw):
    dof = draw(st.integers(1, 7))
    count = draw(st.integers(2, 10))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    path = np.cumsum(rng.uniform(-1.0, 1.0, (count, dof)), axis=0)
    vel = rng.uniform(0.5, 3.0, dof)
    acc = rng.uniform(1.0, 20.0, dof)
    scaling = (draw(st.floats(0.1, 1.0)), draw(st.floats(0.1, 1.0)))
    return path, vel, acc, scaling


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_paths())
def test_random_paths_respect_the_limits_after_resampling(case):
    path, vel, acc, (vs, as_) = case
    result = timed(path, vel, acc, velocity_scaling=vs, acceleration_scaling=as_)
    assert_physical(result, path, vel * vs, acc * as_)
    assert result.max_velocity_ratio <= 1.0 + 1e-6
    assert result.max_acceleration_ratio <= 1.0 + 1e-6


def test_sparse_paths_stay_close_to_the_polyline():
    rng = np.random.default_rng(5)
    deviations = []
    for _ in range(10):
        vertices = rng.uniform(-1.5, 1.5, (4, 7))  # raw planner vertices, sharp corners
        result = timed(vertices)
        deviations.append(assert_physical(result, vertices, VEL, ACC))
        assert result.max_path_deviation <= 1.1 * DEFAULT_PATH_TOLERANCE
    print(f"max distance of the timed trajectory to the polyline: {max(deviations):.4f} rad")


def test_dense_interpolated_input_is_thinned_before_timing():
    rng = np.random.default_rng(11)
    vertices = rng.uniform(-1.5, 1.5, (5, 7))
    steps = [np.linspace(a, b, 200, endpoint=False) for a, b in itertools.pairwise(vertices)]
    dense = np.vstack([*steps, vertices[-1:]])
    result = timed(dense)
    assert_physical(result, vertices, VEL, ACC)  # the same polyline, fewer segments
    assert result.num_gridpoints < 400  # not 2 per input waypoint
    assert result.trajectory.num_points < 100


def test_duplicates_are_removed():
    path = np.array([[0.0, 0.0], [0.0, 0.0], [0.5, 0.2], [0.5, 0.2], [0.5, 0.2 + 1e-8], [1.0, 1.0]])
    result = timed(path)
    assert_physical(result, path, VEL[:2], ACC[:2])
    assert np.all(np.abs(np.diff(result.trajectory.positions, axis=0)).max(axis=1) > 1e-6)
    assert len(remove_duplicates(path)) == 3


def test_two_point_path_is_time_optimal():
    # One joint moves 1 rad at v = 1 rad/s, a = 4 rad/s²: accelerate 0.25 s,
    # cruise 0.75 s, decelerate 0.25 s.
    result = time_parameterize(JointTrajectory(("a",), [[0.0], [1.0]]), [1.0], [4.0])
    assert_physical(result, np.array([[0.0], [1.0]]), [1.0], [4.0])
    assert result.duration == pytest.approx(1.25, rel=5e-3)
    # Too short to reach full speed: t = 2 sqrt(d / a).
    short = time_parameterize(JointTrajectory(("a",), [[0.0], [0.1]]), [1.0], [4.0])
    assert short.duration == pytest.approx(2 * np.sqrt(0.1 / 4.0), rel=5e-3)


def test_scaling_factors_slow_the_motion_down():
    path = np.array([[0.0, 0.0], [1.0, -1.0]])
    full = timed(path)
    slow = timed(path, velocity_scaling=0.5, acceleration_scaling=0.25)
    assert_physical(slow, path, VEL[:2] * 0.5, ACC[:2] * 0.25)
    assert slow.duration > 1.9 * full.duration


@pytest.mark.parametrize(
    ("positions", "comment"),
    [([[0.3, 0.4]], "single waypoint"), ([[0.3, 0.4]] * 5, "no motion: all waypoints coincide")],
)
def test_no_motion_gives_a_zero_duration_trajectory(positions, comment):
    result = timed(positions)
    assert result.success and result.comment == comment
    traj = result.trajectory
    assert traj.num_points == 1 and traj.duration == 0.0
    assert np.all(traj.velocities == 0) and np.all(traj.accelerations == 0)
    q, qd, _ = result.sample([0.0, 1.0])
    assert np.all(q == [0.3, 0.4]) and np.all(qd == 0)


def test_uniform_resampling():
    path = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])
    result = timed(path, sample_dt=0.02)
    assert_physical(result, path, VEL[:2], ACC[:2])
    assert np.diff(result.trajectory.times).max() <= 0.02 + 1e-12


def test_reversed_trajectory_is_within_the_limits_too():
    path = np.array([[0.0, 0.0, 0.0], [0.5, 1.0, -0.2], [1.0, 0.2, 0.4]])
    result = timed(path)
    backward = result.trajectory.reversed()
    assert check_limits(backward, VEL[:3], ACC[:3]) == []
    assert np.array_equal(backward.positions[0], path[-1])


def test_infeasible_input_is_a_failure_with_a_comment():
    path = JointTrajectory(("a", "b"), [[0.0, 0.0], [1.0, 1.0]])
    result = time_parameterize(path, [1.0, 0.0], [1.0, 1.0])
    assert not result.success and result.trajectory is path
    assert result.comment == "joint 'b' moves 1 but its velocity limit is 0"
    with pytest.raises(ValueError, match="no timed trajectory"):
        result.sample([0.0])
    # A joint that does not move may have a zero limit.
    still = time_parameterize(JointTrajectory(("a", "b"), [[0.0, 0.0], [1.0, 0.0]]), [1, 0], [1, 1])
    assert still.success


def test_malformed_input_raises():
    path = JointTrajectory(("a",), [[0.0], [1.0]])
    with pytest.raises(ValueError, match="scaling"):
        time_parameterize(path, [1.0], [1.0], velocity_scaling=0.0)
    with pytest.raises(ValueError, match="non-negative"):
        time_parameterize(path, [-1.0], [1.0])
    with pytest.raises(ValueError, match="2 values for 1 joints"):
        time_parameterize(path, [1.0, 1.0], [1.0])


def test_check_limits_describes_violations():
    traj = JointTrajectory(
        ("a", "b"),
        [[0.0, 0.0], [0.1, 0.0], [0.2, 0.0]],
        times=[0.0, 0.1, 0.2],
        velocities=[[0.0, 0.0], [1.5, 0.0], [0.0, 0.0]],
        accelerations=[[10.0, 0.0], [0.0, 0.0], [-10.0, 0.0]],
    )
    problems = check_limits(traj, [1.0, 1.0], [20.0, 20.0])
    assert problems == ["joint 'a' velocity 1.5 at t=0.100 s exceeds the limit 1 (+1%)"]
    assert check_limits(traj, [1.5, 1.0], [20.0, 20.0]) == []
    assert check_limits(JointTrajectory(("a",), [[0.0]]), 1.0, 1.0) == [
        "trajectory is not time-parameterized"
    ]
    stuck = JointTrajectory(("a",), [[0.0], [1.0]], times=[0.0, 0.0])
    assert check_limits(stuck, 1.0, 1.0)[0].startswith("times are not strictly increasing")


def test_timing_imports_neither_toppra_nor_matplotlib():
    script = textwrap.dedent(
        """
        import sys
        import taskc.timing
        from taskc.robot.trajectory import JointTrajectory
        r = taskc.timing.time_parameterize(JointTrajectory(("a",), [[0.0], [1.0]]), 1.0, 1.0)
        assert r.success
        print(sorted(m for m in sys.modules if m.split(".")[0] in ("toppra", "matplotlib")))
        """
    )
    done = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=60, check=False
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"
