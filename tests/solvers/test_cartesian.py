import itertools

import numpy as np
import pinocchio as pin
import pytest
from solver_scenes import box_scene, independent_recheck, panda

from taskc.solvers.cartesian import CartesianSettings, CartesianSolver
from taskc.timing import check_limits


def ready():
    return panda().state("ready")


def distance_to_segment(p, a, b):
    u = b - a
    f = np.clip((p - a) @ u / (u @ u), 0.0, 1.0)
    return float(np.linalg.norm(p - (a + f * u)))


def tcp_positions(result, frame="tcp", step=0.002):
    """tcp positions along the returned trajectory, interpolated finely between waypoints."""
    robot = panda()
    full = result.full_positions()
    points = []
    for a, b in itertools.pairwise(full):
        n = max(1, int(np.ceil(np.abs(b - a).max() / step)))
        points += [robot.fk(a + f * (b - a), frame).translation for f in np.arange(n) / n]
    points.append(robot.fk(full[-1], frame).translation)
    return np.array(points)


def test_ten_centimetre_approach_stays_within_a_millimetre_of_the_line():
    robot = panda()
    start = robot.fk(ready(), "tcp")
    target = pin.SE3(start.rotation, start.translation + np.array([0.0, 0.0, -0.10]))
    result = CartesianSolver().plan_to_pose(box_scene(), "tcp", None, target, "panda_arm")
    assert result.success, result.comment
    assert result.comment == "achieved fraction: 1" and result.fraction == 1.0
    deviation = max(
        distance_to_segment(p, start.translation, target.translation) for p in tcp_positions(result)
    )
    assert deviation <= 1e-3
    reached = robot.fk(result.end_state, "tcp")
    assert np.linalg.norm(reached.translation - target.translation) <= 1e-4
    idx = result.joint_indices
    assert (
        check_limits(result.trajectory, robot.velocity_limits[idx], robot.acceleration_limits[idx])
        == []
    )
    assert independent_recheck(box_scene(), result.full_positions()) is None


def test_rotation_is_interpolated_by_slerp():
    robot = panda()
    start = robot.fk(ready(), "tcp")
    rotation = start.rotation @ pin.utils.rotate("z", 0.8)
    target = pin.SE3(rotation, start.translation + np.array([0.05, 0.05, -0.05]))
    result = CartesianSolver().plan_to_pose(box_scene(), "tcp", None, target, "panda_arm")
    assert result.success, result.comment
    omega = pin.log3(start.rotation.T @ target.rotation)
    for q in result.full_positions():
        pose = robot.fk(q, "tcp")
        # Progress along the line from the position, and the rotation expected there.
        delta = target.translation - start.translation
        s = float(np.clip((pose.translation - start.translation) @ delta / (delta @ delta), 0, 1))
        expected = start.rotation @ pin.exp3(s * omega)
        assert np.linalg.norm(pin.log3(expected.T @ pose.rotation)) <= 0.011
    reached = robot.fk(result.end_state, "tcp")
    assert np.linalg.norm(pin.log6(reached.actInv(target)).vector) <= 1e-3


def test_blocked_by_the_obstacle_reports_the_achieved_fraction():
    robot = panda()
    start = robot.fk(ready(), "tcp")
    target = pin.SE3(start.rotation, start.translation + np.array([0.3, 0.0, -0.1]))
    result = CartesianSolver().plan_to_pose(box_scene(), "tcp", None, target, "panda_arm")
    assert not result.success
    assert result.comment.startswith("min_fraction not met. Achieved: 0.3")
    assert "is in collision: obstacle - panda_hand" in result.comment
    assert 0.0 < result.fraction < 1.0
    assert result.trajectory is not None and result.trajectory.is_timed  # the partial path
    assert independent_recheck(box_scene(), result.full_positions()) is None
    assert any("obstacle" in m.data["pair"] for m in result.markers)
    # The same request with a lower min_fraction succeeds with the partial path.
    relaxed = CartesianSolver(CartesianSettings(min_fraction=0.2))
    partial = relaxed.plan_to_pose(box_scene(), "tcp", None, target, "panda_arm")
    assert partial.success and partial.fraction == pytest.approx(result.fraction)


def test_joint_goal_moves_the_tip_link_straight():
    robot = panda()
    goal = robot.state({"panda_joint2": -0.6, "panda_joint4": -2.0}, base=ready())
    result = CartesianSolver().plan(box_scene(), goal, "panda_arm")
    assert result.success, result.comment
    a, b = robot.fk(ready(), "panda_link8").translation, robot.fk(goal, "panda_link8").translation
    assert max(distance_to_segment(p, a, b) for p in tcp_positions(result, "panda_link8")) <= 1e-3
    assert np.linalg.norm(robot.fk(result.end_state, "panda_link8").translation - b) <= 1e-4


def test_unreachable_target_fails_with_a_comment():
    robot = panda()
    start = robot.fk(ready(), "tcp")
    target = pin.SE3(start.rotation, start.translation + np.array([0.0, 0.0, 1.5]))
    result = CartesianSolver().plan_to_pose(box_scene(), "tcp", None, target, "panda_arm")
    assert not result.success
    assert result.comment.startswith("min_fraction not met. Achieved: ")
    assert "no IK solution at step" in result.comment or "jump" in result.comment


def test_a_joint_space_jump_is_caught_by_the_precision_check(monkeypatch):
    # IK past the middle of the line lands on another redundancy branch (the
    # elbow swung round): every step is a valid IK solution, the jump between
    # them is not a straight line. Subdivision cannot remove it: the path stops.
    import taskc.solvers.cartesian as cartesian

    robot = panda()
    start = robot.fk(ready(), "tcp")
    target = pin.SE3(start.rotation, start.translation + np.array([0.0, 0.0, -0.10]))
    original = cartesian._Walker._ik

    def branchy_ik(self, pose, seed):
        s = (start.translation[2] - pose.translation[2]) / 0.10
        if s >= 0.5:
            seed = seed.copy()
            seed[2] += 0.8  # panda_joint3: a different elbow position
        return original(self, pose, seed)

    calls = []

    def counted(self, pose, seed):
        calls.append(1)
        return branchy_ik(self, pose, seed)

    monkeypatch.setattr(cartesian._Walker, "_ik", counted)
    result = CartesianSolver().plan_to_pose(box_scene(), "tcp", None, target, "panda_arm")
    assert not result.success
    assert (
        result.comment == "min_fraction not met. Achieved: 0.5 (joint-space jump near fraction 0.5)"
    )
    assert result.fraction == pytest.approx(0.5)
    assert len(calls) < 100, len(calls)
    # The partial path ends before the jump and stays on the line.
    assert result.trajectory is not None
    a, b = start.translation, target.translation
    assert max(distance_to_segment(p, a, b) for p in tcp_positions(result)) <= 1e-3
