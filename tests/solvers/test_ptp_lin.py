"""The Pilz-style planners: PTP's synchronized trapezoid, LIN's straight line under speed limits.

The profiles are checked from the trajectories' positions alone (finite
differences, forward kinematics), not from the velocities the planners store.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from solver_scenes import GROUP, around_the_box, box_scene, independent_recheck, panda

from taskc.solvers.factory import make_solver
from taskc.solvers.lin import LinSettings, LinSolver
from taskc.solvers.ptp import PtpSettings, PtpSolver
from taskc.timing import LIMIT_MARGIN, check_limits


def _arm():
    robot = panda()
    idx = np.asarray(robot.group(GROUP).joint_indices)
    return robot, idx


def _mean_velocities(times: np.ndarray, positions: np.ndarray) -> np.ndarray:
    return np.diff(positions, axis=0) / np.diff(times)[:, None]


def _assert_within_joint_limits(result, v_scale: float = 1.0, a_scale: float = 1.0) -> None:
    robot, idx = _arm()
    traj = result.trajectory
    vmax = robot.velocity_limits[idx] * v_scale
    amax = robot.acceleration_limits[idx] * a_scale
    assert check_limits(traj, vmax, amax) == []
    mean = _mean_velocities(traj.times, traj.positions)
    assert np.all(np.abs(mean) <= vmax * (1 + LIMIT_MARGIN))
    assert np.allclose(traj.velocities[[0, -1]], 0.0)


# ---------------------------------------------------------------------------- PTP


def _ptp_case():
    _robot, idx = _arm()
    scene = box_scene()
    goal = scene.q.copy()
    goal[idx] += np.array([0.8, -0.3, 0.2, 0.4, -0.5, 0.3, 1.2])
    return scene, goal


@pytest.mark.parametrize("scaling", [1.0, 0.3])
def test_ptp_all_joints_start_and_stop_together_on_one_profile(scaling):
    _robot, idx = _arm()
    scene, goal = _ptp_case()
    solver = PtpSolver(
        PtpSettings(max_velocity_scaling_factor=scaling, max_acceleration_scaling_factor=scaling)
    )
    result = solver.plan(scene, goal, GROUP)
    assert result.success, result.comment
    traj = result.trajectory
    assert np.allclose(traj.positions[0], scene.q[idx])
    assert np.allclose(traj.positions[-1], goal[idx])
    # Synchronized: every joint has covered the same fraction of its way at every time.
    delta = goal[idx] - scene.q[idx]
    progress = (traj.positions - scene.q[idx]) / delta
    assert np.allclose(progress, progress[:, :1], atol=1e-9)
    _assert_within_joint_limits(result, scaling, scaling)


def test_ptp_is_time_optimal_the_slowest_joint_sets_the_time():
    # Joint 7 moves farthest relative to its limits: it alone reaches its velocity limit
    # and the duration is that of its own time-optimal trapezoid.
    robot, idx = _arm()
    scene, goal = _ptp_case()
    result = PtpSolver().plan(scene, goal, GROUP)
    traj = result.trajectory
    delta = np.abs(goal[idx] - scene.q[idx])
    vmax, amax = robot.velocity_limits[idx], robot.acceleration_limits[idx]
    own = [
        d / v + v / a if d > v * v / a else 2 * np.sqrt(d / a)
        for d, v, a in zip(delta, vmax, amax, strict=True)
    ]
    lead = int(np.argmax(own))
    assert traj.times[-1] == pytest.approx(max(own), rel=1e-9)
    peak = np.abs(_mean_velocities(traj.times, traj.positions)).max(axis=0)
    assert peak[lead] == pytest.approx(vmax[lead], rel=0.01)
    others = [j for j in range(len(idx)) if j != lead]
    assert np.all(peak[others] < vmax[others])


def test_ptp_profile_is_a_trapezoid():
    # The leading joint's acceleration (second differences) is +a, then 0, then -a.
    robot, idx = _arm()
    scene, goal = _ptp_case()
    traj = PtpSolver(PtpSettings(sample_time=0.005)).plan(scene, goal, GROUP).trajectory
    j = int(np.argmax(np.abs(goal[idx] - scene.q[idx]) / robot.velocity_limits[idx]))
    t, q = traj.times, traj.positions[:, j]
    v = np.diff(q) / np.diff(t)
    mid = (t[:-1] + t[1:]) / 2
    acc = np.diff(v) / np.diff(mid)
    sign = np.sign(goal[idx][j] - scene.q[idx][j])
    phases = np.sign(np.round(sign * acc / np.abs(acc).max(), 3))
    runs = [int(p) for k, p in enumerate(phases) if k == 0 or p != phases[k - 1]]
    assert runs == [1, 0, -1]
    plateau = np.abs(v) > 0.999 * np.abs(v).max()
    assert plateau.sum() > 3  # a cruise phase at the limit


def test_ptp_through_the_box_fails_and_names_the_collision():
    start, goal = around_the_box()[0]
    scene = box_scene().with_state(start)
    result = PtpSolver().plan(scene, goal, GROUP)
    assert not result.success
    assert "obstacle" in result.comment
    assert independent_recheck(scene, np.vstack([start, goal]), step=0.01) is not None


def test_ptp_pose_goal_goes_through_ik():
    robot, _idx = _arm()
    start, _goal = around_the_box()[1]
    scene = box_scene().with_state(start)
    target = robot.fk(start, "tcp") * pin.SE3(np.eye(3), np.array([0.0, 0.05, -0.05]))
    result = PtpSolver().plan_to_pose(scene, "tcp", None, target, GROUP)
    assert result.success, result.comment
    reached = robot.fk(result.end_state, "tcp")
    assert np.linalg.norm(pin.log6(reached.actInv(target)).vector) < 1e-3


# ---------------------------------------------------------------------------- LIN


def _lin_case(shift=(0.0, 0.3, 0.0)):
    robot, _idx = _arm()
    scene = box_scene()
    begin = robot.fk(scene.q, "tcp")
    target = pin.SE3(begin.rotation, begin.translation + np.asarray(shift))
    scene = scene.with_state(scene.q)
    return robot, scene, begin, target


def _tcp_path(robot, scene, result) -> list[pin.SE3]:
    return [robot.fk(q, "tcp") for q in result.full_positions()]


def test_lin_keeps_the_frame_on_the_straight_line():
    robot, scene, begin, target = _lin_case((0.0, -0.2, 0.1))
    scene = scene.with_state(scene.q)
    result = LinSolver().plan_to_pose(scene, "tcp", None, target, GROUP)
    assert result.success, result.comment
    direction = (target.translation - begin.translation) / np.linalg.norm(
        target.translation - begin.translation
    )
    for pose in _tcp_path(robot, scene, result):
        offset = pose.translation - begin.translation
        assert np.linalg.norm(offset - direction * (offset @ direction)) < 1e-6
        assert np.linalg.norm(pin.log3(begin.rotation.T @ pose.rotation)) < 1e-6
    assert np.linalg.norm(pin.log6(_tcp_path(robot, scene, result)[-1].actInv(target))) < 1e-6
    _assert_within_joint_limits(result)


@pytest.mark.parametrize("scaling", [0.1, 0.25])
def test_lin_cartesian_speed_peaks_at_its_limit_with_a_trapezoid(scaling):
    robot, scene, _begin, target = _lin_case()
    settings = LinSettings(max_velocity_scaling_factor=scaling, max_acceleration_scaling_factor=1.0)
    result = LinSolver(settings).plan_to_pose(scene, "tcp", None, target, GROUP)
    assert result.success, result.comment
    times = result.trajectory.times
    xyz = np.array([p.translation for p in _tcp_path(robot, scene, result)])
    speed = np.linalg.norm(np.diff(xyz, axis=0), axis=1) / np.diff(times)
    limit = settings.max_trans_vel * scaling
    assert speed.max() <= limit * 1.01
    assert speed.max() >= limit * 0.99
    cruise = speed > 0.99 * limit
    # one contiguous cruise phase, rising before it and falling after it
    first, last = np.flatnonzero(cruise)[[0, -1]]
    assert cruise[first : last + 1].all()
    assert np.all(np.diff(speed[: first + 1]) >= -1e-6)
    assert np.all(np.diff(speed[last:]) <= 1e-6)
    accel = np.abs(np.diff(speed)) / np.diff((times[:-1] + times[1:]) / 2)
    assert accel.max() <= settings.max_trans_acc * 1.01


def test_lin_slows_down_for_the_joint_limits():
    # Fast Cartesian limits would ask more of the joints than they can: the motion is
    # slowed uniformly until the joints keep their limits.
    _robot, scene, _begin, target = _lin_case()
    fast = LinSettings(max_trans_vel=20.0, max_trans_acc=200.0)
    result = LinSolver(fast).plan_to_pose(scene, "tcp", None, target, GROUP)
    assert result.success, result.comment
    assert "slowed" in result.comment
    _assert_within_joint_limits(result)


def test_lin_through_the_box_fails():
    robot, scene, begin, _ = _lin_case()
    start, _goal = around_the_box()[0]
    scene = box_scene().with_state(start)
    begin = robot.fk(start, "tcp")
    target = pin.SE3(begin.rotation, begin.translation + np.array([0.0, 0.7, 0.0]))
    result = LinSolver().plan_to_pose(scene, "tcp", None, target, GROUP)
    assert not result.success
    assert "obstacle" in result.comment


def test_lin_joint_goal_moves_the_tip_link_straight():
    robot, idx = _arm()
    scene = box_scene()
    goal = scene.q.copy()
    goal[idx[0]] += 0.3
    result = LinSolver().plan(scene, goal, GROUP)
    assert result.success, result.comment
    tip = robot.group(GROUP).tip_link
    end = robot.fk(result.end_state, tip)
    wanted = robot.fk(goal, tip)
    assert np.linalg.norm(pin.log6(end.actInv(wanted)).vector) < 1e-6
    # the redundant joints followed the joint-space line: the joint goal itself is reached
    assert result.end_state[idx] == pytest.approx(goal[idx], abs=1e-6)


def test_factory_builds_ptp_and_lin_with_their_settings():
    ptp = make_solver("ptp", {"ptp": {"sample_time": 0.02, "max_velocity_scaling_factor": 0.5}})
    assert isinstance(ptp, PtpSolver)
    assert ptp.settings.sample_time == 0.02
    assert ptp.settings.max_velocity_scaling_factor == 0.5
    lin = make_solver("lin", {"lin": {"max_trans_vel": 0.5}})
    assert isinstance(lin, LinSolver)
    assert lin.settings.max_trans_vel == 0.5


CONNECT_TASK = """\
task: connect with {kind}
robot: panda
start: ready
planners:
  industrial: {{{kind}: {{max_velocity_scaling_factor: 0.5}}}}
stages:
  - fixed_state: from
    state: ready
  - connect: connect
    planners: {{panda_arm: industrial}}
  - fixed_state: to
    state: {{named: ready, joints: {{panda_joint1: 0.4, panda_joint4: -2.0}}}}
"""


@pytest.mark.parametrize("kind", ["ptp", "lin"])
def test_connect_plans_with_ptp_and_lin(tmp_path, kind):
    from typer.testing import CliRunner

    from taskc.check import check_solution_file
    from taskc.cli.app import app
    from taskc.record.solution_file import read_solution_file

    task = tmp_path / "task.yaml"
    task.write_text(CONNECT_TASK.format(kind=kind), encoding="utf-8")
    out = tmp_path / "out"
    result = CliRunner().invoke(app, ["plan", str(task), "--no-record", "--out", str(out)])
    assert result.exit_code == 0, result.output
    report = check_solution_file(out / "solution.json")
    assert report.ok and report.solutions, "\n".join(report.lines())
    (solution,) = read_solution_file(out / "solution.json").solutions
    (motion,) = solution.segments
    assert motion.stage == "connect"
    robot, idx = _arm()
    positions = motion.positions()
    assert motion.joint_names == list(robot.group(GROUP).joint_names)
    if kind == "ptp":  # synchronized: one common progress of every joint
        progress = (positions - positions[0]) / (positions[-1] - positions[0] + 1e-300)
        moving = np.abs(positions[-1] - positions[0]) > 1e-9
        assert np.allclose(progress[:, moving], progress[:, moving][:, :1], atol=1e-6)
    else:  # the tip link on a straight line
        q = robot.state("ready")
        tip = robot.group(GROUP).tip_link
        xyz = []
        for row in positions:
            q[idx] = row
            xyz.append(robot.fk(q, tip).translation)
        xyz = np.array(xyz)
        line = (xyz[-1] - xyz[0]) / np.linalg.norm(xyz[-1] - xyz[0])
        off = xyz - xyz[0]
        assert np.abs(off - np.outer(off @ line, line)).max() < 1e-6
