"""IK: every solution reaches its target within tolerance and limits; search is reproducible."""

from __future__ import annotations

import time

import numpy as np
import pinocchio as pin
import pytest

from taskc.robot import RobotModel, load_robot, solution_distance, solve_ik
from taskc.robot.ik import wrap_toward, wrapping_joints

POS_TOL, ROT_TOL = 1e-4, 1e-3


def assert_reaches(
    robot: RobotModel, q: np.ndarray, frame: str, target: pin.SE3, offset: pin.SE3 | None = None
) -> None:
    pose = robot.fk(q, frame)
    if offset is not None:
        pose = pose * offset
    assert np.linalg.norm(pose.translation - target.translation) <= POS_TOL
    assert np.linalg.norm(pin.log3(pose.rotation.T @ target.rotation)) <= ROT_TOL
    assert robot.within_limits(q)


def random_target(robot: RobotModel, rng: np.random.Generator, group: str, frame: str) -> pin.SE3:
    return robot.fk(robot.random_state(rng, group), frame)


def test_random_reachable_targets(panda: RobotModel) -> None:
    rng = np.random.default_rng(7)
    found = 0
    for _ in range(40):
        target = random_target(panda, rng, "panda_arm", "panda_hand_tcp")
        solutions = solve_ik(panda, "panda_arm", "panda_hand_tcp", target, rng=rng, timeout=0.2)
        found += bool(solutions)
        for q in solutions:
            assert_reaches(panda, q, "panda_hand_tcp", target)
    assert found >= 39


def test_offset_and_tool_frame(panda: RobotModel) -> None:
    rng = np.random.default_rng(1)
    offset = pin.SE3(pin.rpy.rpyToMatrix(1.571, 0.785, 1.571), np.array([0.0, 0.0, 0.1]))
    target = panda.fk(panda.state("ready"), "panda_link8") * offset
    target.translation += np.array([0.05, 0.1, -0.1])
    solutions = solve_ik(
        panda,
        "panda_arm",
        "panda_link8",
        target,
        offset=offset,
        rng=rng,
        max_solutions=3,
        timeout=0.5,
    )
    assert solutions
    for q in solutions:
        assert_reaches(panda, q, "panda_link8", target, offset)


def test_joints_outside_the_group_keep_the_seed(panda: RobotModel) -> None:
    seed = panda.state(["ready", "open"])
    target = panda.fk(panda.state("extended"), "tcp")
    (q,) = solve_ik(panda, "panda_arm", "tcp", target, seed=seed, timeout=0.5)
    assert q[7] == 0.035


def test_seed_is_tried_first(panda: RobotModel) -> None:
    goal = panda.state("ready")
    target = panda.fk(goal, "tcp")
    seed = goal + np.r_[np.full(7, 0.05), 0.0]
    (q,) = solve_ik(panda, "panda_arm", "tcp", target, seed=seed, max_attempts=1)
    assert solution_distance(q, goal) < 0.05


def test_same_seed_same_solutions(panda: RobotModel) -> None:
    target = random_target(panda, np.random.default_rng(5), "panda_arm", "tcp")
    runs = [
        solve_ik(
            panda,
            "panda_arm",
            "tcp",
            target,
            rng=np.random.default_rng(11),
            max_solutions=3,
            max_attempts=200,
            timeout=5.0,
        )
        for _ in range(2)
    ]
    assert len(runs[0]) == len(runs[1]) == 3
    for a, b in zip(*runs, strict=True):
        np.testing.assert_array_equal(a, b)


def test_min_solution_distance(panda: RobotModel) -> None:
    target = panda.fk(panda.state("ready"), "tcp")
    solutions = solve_ik(
        panda,
        "panda_arm",
        "tcp",
        target,
        rng=np.random.default_rng(2),
        max_solutions=6,
        min_solution_distance=1.0,
        timeout=1.0,
    )
    assert len(solutions) >= 2
    for i, a in enumerate(solutions):
        assert_reaches(panda, a, "tcp", target)
        for b in solutions[:i]:
            assert solution_distance(a, b) >= 1.0


def test_is_valid_rejects(panda: RobotModel) -> None:
    target = panda.fk(panda.state("ready"), "tcp")
    calls: list[np.ndarray] = []

    def positive_joint1(q: np.ndarray) -> bool:
        calls.append(q.copy())
        return bool(q[0] > 0.2)

    solutions = solve_ik(
        panda,
        "panda_arm",
        "tcp",
        target,
        rng=np.random.default_rng(0),
        is_valid=positive_joint1,
        max_solutions=2,
        timeout=1.0,
    )
    assert calls
    assert solutions and all(q[0] > 0.2 for q in solutions)


def test_unreachable_returns_empty_within_timeout(panda: RobotModel) -> None:
    target = pin.SE3(np.eye(3), np.array([2.0, 0.0, 0.5]))  # 2 m away: out of reach
    start = time.perf_counter()
    assert solve_ik(panda, "panda_arm", "tcp", target, timeout=0.05) == []
    assert time.perf_counter() - start < 0.05 + 0.02


def test_underactuated_group(testbot: RobotModel) -> None:
    q_goal = testbot.state("side")
    target = testbot.fk(q_goal, "grasp")
    solutions = solve_ik(testbot, "arm", "grasp", target, rng=np.random.default_rng(0), timeout=0.5)
    assert solutions
    assert_reaches(testbot, solutions[0], "grasp", target)


@pytest.mark.parametrize("group", ["left_arm", "right_arm"])
def test_baxter_arms(group: str) -> None:
    from taskc.robot import load_robot

    baxter = load_robot("baxter")
    tip = baxter.group(group).tip_link
    assert tip is not None
    rng = np.random.default_rng(4)
    target = baxter.fk(baxter.random_state(rng, group), tip)
    (q,) = solve_ik(baxter, group, tip, target, rng=rng, timeout=0.5)
    assert_reaches(baxter, q, tip, target)
    other = [i for i in range(baxter.nq) if i not in baxter.group(group).joint_indices]
    np.testing.assert_array_equal(q[other], baxter.neutral()[other])


def test_seed_must_be_a_full_state(panda: RobotModel) -> None:
    with pytest.raises(ValueError, match="seed must be a full state vector of size 8"):
        solve_ik(panda, "panda_arm", "tcp", pin.SE3.Identity(), seed=np.zeros(7))


def test_non_contiguous_group() -> None:
    from taskc.robot import load_robot

    baxter = load_robot("baxter")
    rng = np.random.default_rng(9)
    target = baxter.fk(baxter.random_state(rng, "both_arms"), "right_gripper")
    solutions = solve_ik(baxter, "both_arms", "right_gripper", target, rng=rng, timeout=0.5)
    assert solutions
    assert_reaches(baxter, solutions[0], "right_gripper", target)
    assert solutions[0][0] == baxter.neutral()[0]  # head_pan is not in the group


def test_joints_with_more_than_a_turn_of_range() -> None:
    ur5 = load_robot("ur5")
    names = [ur5.joint_names[i] for i in wrapping_joints(ur5)]
    # The elbow's limits are ±π (exactly one turn), the finger is prismatic.
    assert names == [
        "shoulder_pan_joint",
        "shoulder_lift_joint",
        "wrist_1_joint",
        "wrist_2_joint",
        "wrist_3_joint",
    ]
    assert len(wrapping_joints(load_robot("panda"))) == 0


def test_wrap_toward_takes_the_turn_nearest_the_reference_within_limits() -> None:
    lower, upper = np.full(3, -2 * np.pi), np.full(3, 2 * np.pi)
    q = np.array([6.0, -0.5, 6.2])
    wrap_toward(q, np.array([0.0, 6.0, -6.2]), np.arange(3), lower, upper)
    # 6.2 - 4π would be nearer -6.2 but is outside the limits: -0.08 is the nearest inside.
    np.testing.assert_allclose(q, [6.0 - 2 * np.pi, 2 * np.pi - 0.5, 6.2 - 2 * np.pi])


def test_ur5_solutions_are_on_the_seed_s_turn() -> None:
    """Random restarts land anywhere in ±2π; every solution comes back near the seed."""
    ur5 = load_robot("ur5")
    seed = ur5.state(["up", "close"])
    target = ur5.fk(ur5.state("up") + np.r_[0.4, 0.3, -0.8, 0.2, 0.5, 0.3, 0.0], "tool0")
    solutions = solve_ik(
        ur5,
        "manipulator",
        "tool0",
        target,
        seed=seed,
        rng=np.random.default_rng(3),
        max_solutions=8,
        max_attempts=200,
        timeout=5.0,
    )
    assert len(solutions) >= 4
    wrapped = wrapping_joints(ur5)
    for i, q in enumerate(solutions):
        assert_reaches(ur5, q, "tool0", target)
        assert np.all(np.abs(q[wrapped] - seed[wrapped]) <= np.pi + 1e-9)
        for other in solutions[:i]:
            # Never the same configuration a whole turn of some joints away.
            turns = np.round((q - other) / (2 * np.pi))
            assert solution_distance(q - 2 * np.pi * turns, other) >= 0.1
