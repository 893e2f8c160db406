"""max_cartesian_speed: the limited link's peak speed, measured by FK on the timed waypoints."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from taskc.solvers.factory import make_solver
from taskc.timing import LIMIT_MARGIN, check_limits
from tests.solvers.solver_scenes import GROUP, box_scene, panda


def peak_speed(result, link: str) -> float:
    """Largest distance per time of ``link``'s origin between consecutive waypoints."""
    robot = panda()
    xyz = np.array([robot.fk(q, link).translation for q in result.full_positions()])
    steps = np.linalg.norm(np.diff(xyz, axis=0), axis=1)
    return float((steps / np.diff(result.trajectory.times)).max())


def _joint_goal(scene):
    robot = panda()
    idx = robot.group(GROUP).joint_indices
    goal = scene.q.copy()
    goal[idx] += np.array([0.4, 0.2, -0.2, 0.3, 0.0, -0.2, 0.5])
    return goal


@pytest.mark.parametrize(
    "kind",
    ["cartesian", "joint_interpolation", "ompl", "ptp", "lin"],
)
@pytest.mark.parametrize("limit", [0.05, 0.2])
def test_peak_link_speed_is_the_limit(kind, limit):
    robot = panda()
    scene = box_scene()
    settings = {"max_cartesian_speed": limit, "cartesian_speed_limited_link": "panda_hand"}
    if kind == "ompl":
        settings["ompl"] = "RRTConnect"
    solver = make_solver(kind, settings)
    if kind in ("cartesian", "lin"):
        begin = robot.fk(scene.q, "tcp")
        target = pin.SE3(begin.rotation, begin.translation + np.array([0.0, 0.25, -0.1]))
        result = solver.plan_to_pose(scene, "tcp", None, target, GROUP, rng=1)
    else:
        result = solver.plan(scene, _joint_goal(scene), GROUP, 5.0, rng=1)
    assert result.success, result.comment
    peak = peak_speed(result, "panda_hand")
    assert limit * 0.99 <= peak <= limit * 1.01
    idx = robot.group(GROUP).joint_indices
    traj = result.trajectory
    assert check_limits(traj, robot.velocity_limits[idx], robot.acceleration_limits[idx]) == []
    assert np.allclose(traj.velocities[[0, -1]], 0.0)
    assert traj.speed_limit is not None and traj.speed_limit.link == "panda_hand"
    assert pytest.approx(0.01) == LIMIT_MARGIN


def test_the_limit_defaults_to_the_groups_tip_link():
    robot = panda()
    scene = box_scene()
    solver = make_solver("joint_interpolation", {"max_cartesian_speed": 0.1})
    result = solver.plan(scene, _joint_goal(scene), GROUP)
    assert result.success, result.comment
    tip = robot.group(GROUP).tip_link
    assert result.trajectory.speed_limit.link == tip
    assert peak_speed(result, tip) == pytest.approx(0.1, rel=0.01)


def test_a_slow_motion_is_left_as_it_is():
    scene = box_scene()
    plain = make_solver("joint_interpolation", {}).plan(scene, _joint_goal(scene), GROUP)
    limited = make_solver("joint_interpolation", {"max_cartesian_speed": 50.0}).plan(
        scene, _joint_goal(scene), GROUP
    )
    assert np.array_equal(plain.trajectory.times, limited.trajectory.times)
