import numpy as np
import pinocchio as pin
import pytest
from solver_scenes import box_scene, independent_recheck, panda

from taskc.robot import load_robot
from taskc.scene import Box, CollisionObject, PlanningScene
from taskc.solvers.joint_interpolation import JointInterpolationSettings, JointInterpolationSolver
from taskc.timing import check_limits


def ready():
    return panda().state("ready")


def test_moves_the_group_only_and_honours_max_step():
    solver = JointInterpolationSolver(JointInterpolationSettings(max_step=0.1))
    goal = panda().state({"panda_joint1": 0.8, "panda_joint7": 0.0}, base=ready())
    result = solver.plan(box_scene(), goal, "panda_arm")
    assert result.success, result.comment
    traj = result.trajectory
    assert traj.joint_names == panda().groups["panda_arm"].joint_names
    assert np.abs(np.diff(traj.positions, axis=0)).max() <= 0.1 + 1e-9
    assert np.allclose(traj.positions[0], ready()[:7]) and np.allclose(traj.positions[-1], goal[:7])
    assert np.array_equal(result.end_state, goal)
    assert traj.is_timed and traj.times[0] == 0.0
    idx = result.joint_indices
    assert check_limits(traj, panda().velocity_limits[idx], panda().acceleration_limits[idx]) == []
    assert independent_recheck(box_scene(), result.full_positions()) is None


def test_hand_joint_moves_alone():
    result = JointInterpolationSolver().plan(
        box_scene(), panda().state("open", base=ready()), "hand"
    )
    assert result.success, result.comment
    assert result.trajectory.joint_names == ("panda_finger_joint1",)
    assert result.trajectory.positions[-1, 0] == pytest.approx(0.035)


def test_waypoint_in_collision_names_the_pair():
    goal = panda().state(
        {"panda_joint1": -1.0, "panda_joint2": 0.6, "panda_joint4": -1.5}, base=ready()
    )
    result = JointInterpolationSolver().plan(box_scene(), goal, "panda_arm")
    assert not result.success and result.trajectory is None
    assert result.comment.startswith("waypoint ")
    assert " is in collision: obstacle - panda_" in result.comment
    assert result.markers and result.markers[0].kind == "contact"
    assert "obstacle" in result.markers[0].data["pair"]


def test_start_in_collision_and_goal_out_of_bounds():
    robot = panda()
    scene = box_scene()
    blocked = scene.with_object(
        CollisionObject("blocker", Box((0.1, 0.1, 0.1)), scene.frame_pose("tcp"))
    )
    result = JointInterpolationSolver().plan(blocked, robot.state("extended"), "panda_arm")
    assert result.comment.startswith("start state is in collision: blocker - panda_")
    bad = robot.state({"panda_joint4": 0.5}, base=ready())
    result = JointInterpolationSolver().plan(scene, bad, "panda_arm")
    assert (
        result.comment == "goal state is out of bounds: panda_joint4 = 0.5 > -0.0698 (upper limit)"
    )


def test_obstacle_between_waypoints_is_caught_by_the_dense_check():
    # A thin plate hit for panda_joint1 in about [0.2, 0.46] only; the 0.35 rad
    # waypoints (0.15, 0.5) step over it: only the dense re-check sees it.
    robot = panda()
    pose = pin.SE3(
        pin.utils.rotate("z", 0.3), np.array([0.2 * np.cos(0.3), 0.2 * np.sin(0.3), 0.45])
    )
    plate = CollisionObject("plate", Box((0.15, 0.004, 0.3)), pose)
    scene = PlanningScene(robot, robot.state({"panda_joint1": -0.2}, base=ready()), [plate])
    goal = robot.state({"panda_joint1": 0.85}, base=ready())
    coarse = JointInterpolationSolver(JointInterpolationSettings(max_step=0.35))
    result = coarse.plan(scene, goal, "panda_arm")
    assert not result.success
    prefix = "dense re-check of the path failed: collision between waypoints 1 and 2 of 4: "
    assert result.comment.startswith(prefix) and result.comment.endswith(" - plate")
    assert any(m.kind == "contact" for m in result.markers)


def test_pose_goal_by_ik_and_bad_group():
    robot = panda()
    scene = box_scene()
    target = robot.fk(robot.state({"panda_joint1": 0.3}, base=ready()), "tcp")
    result = JointInterpolationSolver().plan_to_pose(
        scene, "tcp", None, target, "panda_arm", 1.0, rng=1
    )
    assert result.success, result.comment
    reached = robot.fk(result.end_state, "tcp")
    assert np.linalg.norm(pin.log6(reached.actInv(target)).vector) < 1e-3
    with pytest.raises(Exception, match="did you mean 'panda_arm'"):
        JointInterpolationSolver().plan(scene, ready(), "panda_arn")


def test_testbot_is_fast_and_timed():
    robot = load_robot("testbot")
    scene = PlanningScene(robot, robot.state("home"))
    result = JointInterpolationSolver().plan(scene, robot.state("side"), "arm")
    assert result.success, result.comment
    assert result.trajectory.duration > 0


def test_reversed_result_runs_backwards_and_joins_exactly():
    goal = panda().state({"panda_joint1": 0.5}, base=ready())
    forward = JointInterpolationSolver().plan(box_scene(), goal, "panda_arm")
    backward = forward.reversed()
    assert np.array_equal(backward.start_state, forward.end_state)
    assert np.array_equal(backward.end_state, forward.start_state)
    assert np.array_equal(backward.full_positions()[0], goal)
    assert np.all(np.diff(backward.trajectory.times) > 0)
    assert backward.trajectory.duration == pytest.approx(forward.trajectory.duration)
