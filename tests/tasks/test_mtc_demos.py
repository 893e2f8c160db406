"""MTC's demos ported to ``tasks/``: each validates, plans through the CLI and passes the check.

Besides the common path (``taskc validate``, ``taskc plan --no-record``, exit 0,
``taskc check`` on every solution written), each demo's known outcome is
asserted on the solution file, recomputed from its trajectories with the robot
model rather than taken from the planner: the fallback that takes over, the
ranking by clearance, the cost term each alternative is rated with, the pose an
IK solution reaches, the orientation a path constraint keeps.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from typer.testing import CliRunner

from taskc.check import check_solution_file
from taskc.cli.app import app
from taskc.record.solution_file import read_solution_file
from taskc.record.solution_model import (
    PlannedSolution,
    SceneChangeSegment,
    SolutionDocument,
    TrajectorySegment,
)
from taskc.robot import RobotModel, load_robot
from taskc.scene.serialize import scene_from_dict

TASKS = Path(__file__).resolve().parents[2] / "tasks"

DEMOS: dict[str, int] = {
    "cartesian": 1,
    "modular": 1,
    "fallbacks_move_to": 0,
    "ik_clearance_cost": 0,
    "alternative_path_costs": 0,
    "alternatives": 0,
    "fallbacks": 0,
    "merger": 0,
    "compute_ik": 4,
    "constrained": 1,
    "bw_add_object": 0,
    "multi_planner": 0,
    "cartesian_speed": 1,
    "properties": 0,
    "constrained_scene_edit": 0,
}
"""The demos and the ``--max-solutions`` each is planned with (0: exhaustive)."""

SLOW = {"modular", "constrained", "alternative_path_costs"}
"""Demos whose planning takes a second or more."""

TAU = 2 * np.pi

Planned = Callable[[str], SolutionDocument]


def _param(name: str) -> object:
    return pytest.param(name, marks=pytest.mark.slow) if name in SLOW else name


@pytest.fixture(scope="module")
def panda() -> RobotModel:
    """The Panda."""
    return load_robot("panda")


@pytest.fixture(scope="module")
def planned(tmp_path_factory: pytest.TempPathFactory) -> Planned:
    """Plans a demo once per module through ``taskc plan`` and returns its checked file."""
    cache: dict[str, SolutionDocument] = {}

    def plan(name: str) -> SolutionDocument:
        if name not in cache:
            out = tmp_path_factory.mktemp(name)
            args = ["plan", str(TASKS / f"{name}.yaml"), "--no-record", "--out", str(out)]
            args += ["--max-solutions", str(DEMOS[name])]
            result = CliRunner().invoke(app, args)
            assert result.exit_code == 0, result.output
            report = check_solution_file(out / "solution.json")
            assert report.solutions, f"{name}: no solution written"
            assert report.ok, "\n".join(report.lines())
            cache[name] = read_solution_file(out / "solution.json")
        return cache[name]

    return plan


# ------------------------------------------------------------------ helpers


def motions(solution: PlannedSolution) -> list[TrajectorySegment]:
    """The solution's trajectory segments, in order."""
    return [s for s in solution.segments if isinstance(s, TrajectorySegment)]


def start_of(document: SolutionDocument, solution: PlannedSolution) -> np.ndarray:
    """The solution's start state, in the file's joint order."""
    start = solution.start if solution.start is not None else document.start
    return np.array(start.positions, dtype=float)


def states(document: SolutionDocument, segment: TrajectorySegment, q: np.ndarray) -> np.ndarray:
    """Full states (file joint order) along ``segment``, other joints kept at ``q``."""
    columns = [document.joint_names.index(n) for n in segment.joint_names]
    out = np.repeat(q[None], len(segment.points), axis=0)
    out[:, columns] = segment.positions()
    return out


def end_of(document: SolutionDocument, solution: PlannedSolution) -> np.ndarray:
    """The solution's final state (file joint order)."""
    q = start_of(document, solution)
    for segment in motions(solution):
        q = states(document, segment, q)[-1]
    return q


def robot_q(robot: RobotModel, document: SolutionDocument, q: np.ndarray) -> np.ndarray:
    """A file-order state as the robot's state vector."""
    out = np.zeros(len(robot.joint_names))
    for name, value in zip(document.joint_names, q, strict=True):
        out[robot.joint_index(name)] = value
    return out


def named(robot: RobotModel, document: SolutionDocument, *names: str) -> np.ndarray:
    """The named states of ``robot`` in the file's joint order (others neutral)."""
    q = robot.state(list(names))
    return np.array([q[robot.joint_index(n)] for n in document.joint_names])


def link_path(
    robot: RobotModel, document: SolutionDocument, qs: np.ndarray, link: str
) -> list[pin.SE3]:
    """World poses of ``link`` at each state."""
    return [robot.fk(robot_q(robot, document, q), link) for q in qs]


def assert_same_pose(
    robot: RobotModel, document: SolutionDocument, q: np.ndarray, goal: np.ndarray, link: str
) -> None:
    """``link`` is where it is at ``goal`` (1 mm, 1 mrad): a Cartesian planner's joint goal."""
    reached, wanted = link_path(robot, document, np.array([q, goal]), link)
    assert reached.translation == pytest.approx(wanted.translation, abs=1e-3)
    assert np.linalg.norm(pin.log3(wanted.rotation.T @ reached.rotation)) < 1e-3


# ------------------------------------------------------------------ every demo


@pytest.mark.parametrize("path", sorted(TASKS.glob("*.yaml")), ids=lambda p: p.name)
def test_every_task_file_validates(path: Path) -> None:
    """``taskc validate`` accepts every file in ``tasks/`` (nothing is planned)."""
    result = CliRunner().invoke(app, ["validate", str(path)])
    assert result.exit_code == 0, result.output


def test_every_demo_is_in_tasks() -> None:
    """The demos planned here are files in ``tasks/``."""
    assert {p.stem for p in TASKS.glob("*.yaml")} >= set(DEMOS)


WARNED = {"alternatives", "multi_planner"}
"""Demos with an intended warning (a goal outside the joint limits, as upstream)."""


@pytest.mark.parametrize("name", sorted(set(DEMOS) - WARNED))
def test_demo_validates_without_warnings(name: str) -> None:
    """No property of a port goes unread."""
    result = CliRunner().invoke(app, ["validate", str(TASKS / f"{name}.yaml")])
    assert result.exit_code == 0, result.output
    assert "warning" not in result.output


@pytest.mark.parametrize("name", sorted(DEMOS))
def test_demo_file_states_its_origin(name: str) -> None:
    """Each port names its schema, the MTC demo it ports and its deviations."""
    text = (TASKS / f"{name}.yaml").read_text()
    assert text.startswith("# yaml-language-server: $schema=../schemas/task.schema.json\n")
    header = text.split("\ntask:")[0]
    assert "MoveIt Task Constructor" in header
    assert "Deviations:" in header


@pytest.mark.parametrize("name", [_param(n) for n in sorted(DEMOS)])
def test_demo_plans_and_every_solution_checks(name: str, planned: Planned) -> None:
    """``taskc plan`` exits 0, and ``taskc check`` passes on every solution it wrote."""
    document = planned(name)
    assert document.solutions
    costs = [s.cost for s in document.solutions]
    assert costs == sorted(costs)
    assert all(np.isfinite(costs))


# ------------------------------------------------------------------ demo outcomes


def test_cartesian_moves_the_hand_as_stated(panda: RobotModel, planned: Planned) -> None:
    """x +0.2 and y -0.3 translate panda_link8 in the world, rz +45° turns it; back to ready."""
    document = planned("cartesian")
    solution = document.solutions[0]
    by_stage = {s.stage: s for s in motions(solution)}
    assert list(by_stage) == [
        "x +0.2",
        "y -0.3",
        "rz +45°",
        "joint offset",
        "open gripper",
        "connect",
    ]
    q = start_of(document, solution)
    poses: dict[str, tuple[pin.SE3, pin.SE3]] = {}
    for segment in motions(solution):
        path = states(document, segment, q)
        a, b = link_path(panda, document, path[[0, -1]], "panda_link8")
        poses[segment.stage] = (a, b)
        q = path[-1]
    for stage, shift in (("x +0.2", [0.2, 0, 0]), ("y -0.3", [0, -0.3, 0])):
        a, b = poses[stage]
        assert b.translation - a.translation == pytest.approx(shift, abs=1e-3)
        assert np.linalg.norm(pin.log3(a.rotation.T @ b.rotation)) < 1e-3
    a, b = poses["rz +45°"]
    assert b.translation == pytest.approx(a.translation, abs=1e-3)
    turn = pin.log3(b.rotation @ a.rotation.T)  # in the world frame
    assert turn == pytest.approx([0, 0, np.pi / 4], abs=1e-3)
    # The Cartesian planner moves the hand in a straight line to where the joint
    # offset puts it (as MTC's CartesianPath does with a state goal), not the joints.
    offset = states(document, by_stage["joint offset"], q)
    names = document.joint_names
    goal = offset[0].copy()
    goal[names.index("panda_joint1")] += np.pi / 6
    goal[names.index("panda_joint3")] -= np.pi / 6
    assert_same_pose(panda, document, offset[-1], goal, "panda_link8")
    assert end_of(document, solution) == pytest.approx(start_of(document, solution), abs=1e-2)


def test_cartesian_speed_keeps_the_hand_below_its_limit(
    panda: RobotModel, planned: Planned
) -> None:
    """cartesian.py: every Cartesian motion records 0.1 m/s for panda_hand and keeps it."""
    document = planned("cartesian_speed")
    (solution,) = document.solutions
    q = start_of(document, solution)
    for segment in motions(solution):
        path = states(document, segment, q)
        q = path[-1]
        if segment.stage == "moveTo ready":
            assert segment.cartesian_speed_limit is None
            continue
        limit = segment.cartesian_speed_limit
        assert limit is not None and (limit.link, limit.max_speed) == ("panda_hand", 0.1)
        xyz = np.array([p.translation for p in link_path(panda, document, path, "panda_hand")])
        speed = np.linalg.norm(np.diff(xyz, axis=0), axis=1) / np.diff(segment.times())
        assert speed.max() <= 0.1 * 1.01
        if segment.stage in ("x +0.2", "y -0.3"):  # long enough to be limited by it
            assert speed.max() >= 0.1 * 0.99


@pytest.mark.slow
def test_modular_runs_the_template_five_times(panda: RobotModel, planned: Planned) -> None:
    """Five instances of the module, each x, y, rz and back to ready."""
    document = planned("modular")
    solution = document.solutions[0]
    stages = [s.stage for s in motions(solution)]
    module = ["x +0.2", "y -0.3", "rz +45°", "moveTo ready"]
    assert stages == [f"Cartesian Path {k}/{m}" for k in range(1, 6) for m in module]
    q = start_of(document, solution)
    ready = named(panda, document, "ready")
    arm = [document.joint_names.index(f"panda_joint{i}") for i in range(1, 8)]
    for segment in motions(solution):
        q = states(document, segment, q)[-1]
        if segment.stage.endswith("moveTo ready"):
            assert q[arm] == pytest.approx(ready[arm], abs=1e-3)


def test_fallbacks_move_to_falls_through_to_the_first_planner_that_succeeds(
    panda: RobotModel, planned: Planned
) -> None:
    """Each initial state is solved by the first child that can: Cartesian, PTP, RRT."""
    document = planned("fallbacks_move_to")
    names = document.joint_names
    j1, j4 = names.index("panda_joint1"), names.index("panda_joint4")
    used: dict[str, str] = {}
    for solution in document.solutions:
        q = start_of(document, solution)
        # The fixed state's own scene is the solution's start scene (MTC's start_scene).
        boxed = solution.scene is not None and "box" in solution.scene.get("objects", {})
        assert not any(isinstance(s, SceneChangeSegment) for s in solution.segments)
        if boxed:
            initial = "collision avoidance"
        elif q[j4] == pytest.approx(-0.0698):
            initial = "directly reachable"
        else:
            initial = "close in workspace"
        assert q[j1] == pytest.approx(TAU / 8 if initial == "directly reachable" else -TAU / 8)
        (motion,) = motions(solution)
        used[initial] = motion.stage.removeprefix("move to other side/")
        target = named(panda, document, "ready")
        target[j1] = TAU / 8
        end = end_of(document, solution)
        if used[initial] == "Cartesian path":  # reaches the target's hand pose
            assert_same_pose(panda, document, end, target, "panda_link8")
        else:
            arm = [names.index(f"panda_joint{i}") for i in range(1, 8)]
            assert end[arm] == pytest.approx(target[arm], abs=1e-3)
    assert used == {
        "close in workspace": "Cartesian path",
        "directly reachable": "PTP path",
        "collision avoidance": "RRT path",
    }
    stats = {s.path: s for s in document.statistics.stages} if document.statistics else {}
    # The Cartesian path fails twice (the second and third state), PTP once (the box).
    assert stats["move to other side/Cartesian path"].failures == 2
    assert stats["move to other side/PTP path"].failures == 1
    assert stats["move to other side/RRT path"].failures == 0


def test_ik_clearance_cost_ranks_solutions_by_clearance(
    panda: RobotModel, planned: Planned
) -> None:
    """Every IK solution reaches the target; the file's order is by 1 / (clearance + 1e-5)."""
    document = planned("ik_clearance_cost")
    assert len(document.solutions) >= 5
    turned = np.diag([-1.0, 1.0, -1.0])  # AngleAxis(pi, Y)
    target = pin.SE3(turned, np.array([0.3, 0.0, 0.35]))
    clearances = []
    for solution in document.solutions:
        assert not motions(solution)
        q = robot_q(panda, document, start_of(document, solution))
        reached = panda.fk(q, "panda_link8")
        assert reached.translation == pytest.approx(target.translation, abs=1e-3)
        assert np.linalg.norm(pin.log3(target.rotation.T @ reached.rotation)) < 1e-3
        scene = scene_from_dict(panda, document.scene, q)
        distance = scene.min_distance(q, include="world").distance
        assert distance > 0
        assert solution.cost == pytest.approx(1 / (distance + 1e-5), rel=1e-3)
        clearances.append(distance)
    assert clearances == sorted(clearances, reverse=True)
    assert clearances[0] > clearances[-1]


@pytest.mark.slow
def test_alternative_path_costs_rates_each_alternative_with_its_term(
    panda: RobotModel, planned: Planned
) -> None:
    """Five solutions, one per connect; each cost is its own term on its own trajectory."""
    document = planned("alternative_path_costs")
    solutions = {motions(s)[0].stage.removeprefix("connect/"): s for s in document.solutions}
    assert sorted(solutions) == sorted(
        ["path length", "trajectory duration", "eef motion", "elbow motion", "eef rotation"]
    )

    for stage, solution in solutions.items():
        (segment,) = motions(solution)
        qs = states(document, segment, start_of(document, solution))
        expected = term_value(panda, document, stage, segment, qs)
        assert solution.cost == pytest.approx(expected, rel=1e-3), stage
    assert len({round(s.cost, 6) for s in document.solutions}) == 5


def term_value(
    robot: RobotModel,
    document: SolutionDocument,
    stage: str,
    segment: TrajectorySegment,
    qs: np.ndarray,
) -> float:
    """The cost term of the alternative ``stage``, recomputed from its trajectory."""
    if stage == "path length":  # MoveIt's joint distance: the sum of |Δq| over joints and steps
        return float(np.abs(np.diff(qs, axis=0)).sum())
    if stage == "trajectory duration":
        return segment.duration
    link = "panda_link4" if stage == "elbow motion" else "panda_hand"
    poses = itertools.pairwise(link_path(robot, document, qs, link))
    if stage == "eef rotation":
        return sum(float(np.linalg.norm(pin.log3(a.rotation.T @ b.rotation))) for a, b in poses)
    return sum(float(np.linalg.norm(b.translation - a.translation)) for a, b in poses)


def test_alternatives_goal_outside_the_limits_fails_and_the_other_solves(
    planned: Planned,
) -> None:
    """Goal 2's panda_joint1 = -3.0: 1 solution (goal 1) and 1 failure, as upstream."""
    document = planned("alternatives")
    (solution,) = document.solutions
    assert [m.stage for m in motions(solution)] == ["Alternatives/move to goal 1"]
    names = document.joint_names
    arm = [names.index(f"panda_joint{i}") for i in range(1, 8)]
    goal = [1.0, -1.0, 0.0, -2.5, 1.0, 1.0, 1.0]
    assert end_of(document, solution)[arm] == pytest.approx(goal, abs=1e-6)
    stats = {s.path: s for s in document.statistics.stages} if document.statistics else {}
    second = stats["Alternatives/move to goal 2"]
    assert (second.solutions, second.failures) == (0, 1)


def test_multi_planner_reaches_goal_1_by_ptp_and_goal_2_fails(
    panda: RobotModel, planned: Planned
) -> None:
    """PTP (tried first) reaches goal 1 on one synchronized profile; goal 2 is out of bounds."""
    document = planned("multi_planner")
    (solution,) = document.solutions
    (motion,) = motions(solution)
    assert motion.stage == "Alternatives/move to goal 1"
    positions = motion.positions()
    moving = np.abs(positions[-1] - positions[0]) > 1e-9  # panda_joint3 stays at 0
    progress = (positions[:, moving] - positions[0, moving]) / (
        positions[-1, moving] - positions[0, moving]
    )
    assert np.allclose(progress, progress[:, :1], atol=1e-6)  # all joints on one profile
    names = document.joint_names
    arm = [names.index(f"panda_joint{i}") for i in range(1, 8)]
    goal = [1.0, -1.0, 0.0, -2.5, 1.0, 1.0, 1.0]
    assert end_of(document, solution)[arm] == pytest.approx(goal, abs=1e-9)
    stats = {s.path: s for s in document.statistics.stages} if document.statistics else {}
    assert (
        stats["Alternatives/move to goal 2"].solutions,
        stats["Alternatives/move to goal 2"].failures,
    ) == (0, 1)


def test_alternatives_warns_about_the_goal_outside_the_limits() -> None:
    """``validate`` warns (joint, value, limits) and passes; ``--strict`` fails on it."""
    path = TASKS / "alternatives.yaml"
    line = next(i for i, t in enumerate(path.read_text().splitlines(), 1) if "-3.0  " in t)
    result = CliRunner().invoke(app, ["validate", str(path)])
    assert result.exit_code == 0, result.output
    expected = (
        f"{path}:{line}:27: warning: stages[1].stages[1].goal.joints.panda_joint1: "
        "panda_joint1 = -3 is outside its limits [-2.8973, 2.8973]; this goal fails when planned"
    )
    assert result.stdout.splitlines() == [expected]
    strict = CliRunner().invoke(app, ["validate", "--strict", str(path)])
    assert strict.exit_code == 1
    assert strict.stdout.splitlines() == [expected.replace(": warning: ", ": error: ")]


def test_fallbacks_uses_the_first_child_that_succeeds(panda: RobotModel, planned: Planned) -> None:
    """One solution to "extended"; the second child only runs if the first found nothing."""
    document = planned("fallbacks")
    (solution,) = document.solutions
    (motion,) = motions(solution)
    stats = {s.path: s for s in document.statistics.stages} if document.statistics else {}
    first = stats["move to extended/Cartesian path to extended"]
    second = stats["move to extended/joint-space path to extended"]
    if motion.stage.endswith("Cartesian path to extended"):
        assert (second.solutions, second.failures) == (0, 0)
    else:
        assert first.solutions == 0 and first.failures > 0
    extended = named(panda, document, "extended")
    end = end_of(document, solution)
    if motion.stage.endswith("Cartesian path to extended"):  # the hand pose of extended
        assert_same_pose(panda, document, end, extended, "panda_link8")
    else:
        arm = [document.joint_names.index(f"panda_joint{i}") for i in range(1, 8)]
        assert end[arm] == pytest.approx(extended[arm], abs=1e-3)


def test_merger_moves_hand_and_arm_in_one_trajectory(panda: RobotModel, planned: Planned) -> None:
    """The merged motion moves the arm and the hand together and ends at extended + close."""
    document = planned("merger")
    (solution,) = document.solutions
    (motion,) = motions(solution)
    assert "panda_finger_joint1" in motion.joint_names
    assert "panda_joint4" in motion.joint_names
    qs = states(document, motion, start_of(document, solution))
    finger = document.joint_names.index("panda_finger_joint1")
    joint4 = document.joint_names.index("panda_joint4")
    # Both groups start moving together, from the first step on.
    assert qs[0, finger] > qs[1, finger]
    assert qs[0, joint4] < qs[1, joint4]
    goal = named(panda, document, "extended", "close")
    assert qs[-1] == pytest.approx(goal, abs=1e-3)


def test_compute_ik_reaches_the_generated_pose(panda: RobotModel, planned: Planned) -> None:
    """Four IK solutions, each with panda_link8 0.2 m along its own z axis from the start."""
    document = planned("compute_ik")
    assert len(document.solutions) == 4
    for solution in document.solutions:
        start = panda.fk(robot_q(panda, document, start_of(document, solution)), "panda_link8")
        end = panda.fk(robot_q(panda, document, end_of(document, solution)), "panda_link8")
        target = start * pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.2]))
        assert end.translation == pytest.approx(target.translation, abs=1e-3)
        assert np.linalg.norm(pin.log3(target.rotation.T @ end.rotation)) < 1e-3
    # min_solution_distance 0.1 apart, in MoveIt's joint distance (sum of |differences|).
    arm = [document.joint_names.index(f"panda_joint{i}") for i in range(1, 8)]
    ends = [end_of(document, s)[arm] for s in document.solutions]
    gaps = [np.abs(a - b).sum() for i, a in enumerate(ends) for b in ends[i + 1 :]]
    assert min(gaps) >= 0.1


@pytest.mark.slow
def test_constrained_keeps_the_box_level(panda: RobotModel, planned: Planned) -> None:
    """The hand moves 0.4 m along y; the held box keeps MoveIt's x/y tolerance of 0.1 rad.

    The constraint is MoveIt's, per axis of the rotation vector from the start
    orientation (``tolerance: [0.1, 0.1, 3.14]``), not a cone: the box's z axis
    may tilt by up to about 0.14 rad when both axes use their tolerance.
    """
    from scipy.spatial.transform import Rotation

    document = planned("constrained")
    (solution,) = document.solutions
    (motion,) = motions(solution)
    qs = states(document, motion, start_of(document, solution))
    hand = link_path(panda, document, qs, "panda_hand")
    assert hand[-1].translation - hand[0].translation == pytest.approx([0, 0.4, 0], abs=1e-3)
    # The box is rotated 90° about x and rigidly held.
    box_start = Rotation.from_euler("x", np.pi / 2).as_matrix()
    in_hand = hand[0].rotation.T @ box_start
    for pose in hand:
        box = pose.rotation @ in_hand
        error = np.abs(Rotation.from_matrix(box_start.T @ box).as_rotvec())
        assert error[0] <= 0.1 + 1e-3 and error[1] <= 0.1 + 1e-3


def _moveit_error(desired: np.ndarray, current: np.ndarray, parameterization: str) -> np.ndarray:
    """MoveIt's orientation error of ``current`` from ``desired``, computed with scipy."""
    from scipy.spatial.transform import Rotation

    rotation = Rotation.from_matrix(desired.T @ current)
    if parameterization == "rotation_vector":
        return np.abs(rotation.as_rotvec())
    return np.abs(rotation.as_euler("XYZ"))


@pytest.mark.slow
@pytest.mark.parametrize("parameterization", ["rotation_vector", "xyz_euler_angles"])
def test_constrained_demo_within_moveits_tolerances_at_every_waypoint(
    panda: RobotModel, tmp_path: Path, parameterization: str
) -> None:
    """The box's orientation error, MoveIt's metric, within [0.1, 0.1, 3.14] on every waypoint."""
    text = (TASKS / "constrained.yaml").read_text()
    assert "parameterization: rotation_vector" in text
    task = tmp_path / "constrained.yaml"
    task.write_text(text.replace("rotation_vector", parameterization))
    out = tmp_path / "out"
    args = ["plan", str(task), "--no-record", "--out", str(out), "--max-solutions", "1"]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    assert check_solution_file(out / "solution.json").ok
    document = read_solution_file(out / "solution.json")
    (solution,) = document.solutions
    (motion,) = motions(solution)
    hand = link_path(
        panda, document, states(document, motion, start_of(document, solution)), "panda_hand"
    )
    box = pin.Quaternion(0.7071068, 0.7071068, 0.0, 0.0).normalized().matrix()  # (w, x, y, z)
    in_hand = hand[0].rotation.T @ box
    tolerances = np.array([0.1, 0.1, 3.14])
    for pose in hand:
        error = _moveit_error(box, pose.rotation @ in_hand, parameterization)
        assert np.all(error <= tolerances + 1e-9), error


# ------------------------------------------------------ scene-change regressions


def _oracle_world_pairs(
    robot: RobotModel, document: SolutionDocument, scene: dict, qs: np.ndarray
) -> set[tuple[str, str]]:
    """Robot-world contacts along ``qs`` (linearly densified), by python-fcl's own replay."""
    from taskc.scene import Box, Sphere
    from tests.scene.scene_oracle import Oracle

    oracle = Oracle.for_robot(robot)
    for name, entry in scene.get("objects", {}).items():
        shape = Box(tuple(entry["box"])) if "box" in entry else Sphere(entry["sphere"]["radius"])
        pose = pin.XYZQUATToSE3([*entry["pose"]["xyz"], *entry["pose"]["quat"]])
        oracle.add_world(name, shape, pose.homogeneous)
    world = set(scene.get("objects", {}))
    dense = [qs[0]] + [a + f * (b - a) for a, b in itertools.pairwise(qs) for f in STEPS]
    found: set[tuple[str, str]] = set()
    for q in dense:
        found |= {p for p in oracle.colliding(robot_q(robot, document, q)) if world & set(p)}
    return found


STEPS = np.linspace(0.05, 1.0, 20)


def test_bw_add_object_starts_without_the_block(panda: RobotModel, planned: Planned) -> None:
    """MTC's test_bw_add_object: the start scene has only "box"; the edit adds "block"."""
    document = planned("bw_add_object")
    (solution,) = document.solutions
    assert set(document.scene["objects"]) == {"box", "block"}  # the current state's scene
    assert solution.scene is not None
    assert set(solution.scene["objects"]) == {"box"}
    kinds = [
        ("motion", s.stage) if isinstance(s, TrajectorySegment) else (s.scene_change.kind, s.stage)
        for s in solution.segments
    ]
    assert kinds == [("motion", "move"), ("add_object", "add block")]
    change = solution.segments[1]
    assert isinstance(change, SceneChangeSegment)
    assert set(change.scene_change.add_object or {}) == {"block"}
    # An independent replay (own kinematics, python-fcl) finds no contact in the
    # solution's start scene, and the hand's start would be inside the block.
    (motion,) = motions(solution)
    qs = states(document, motion, start_of(document, solution))
    assert _oracle_world_pairs(panda, document, solution.scene, qs) == set()
    assert ("block", "panda_hand") in _oracle_world_pairs(panda, document, document.scene, qs[:1])


def test_one_scene_edit_with_several_changes_is_checked_once(planned: Planned) -> None:
    """constrained.py's add + attach + allow: the fingers touch the box only within the edit."""
    document = planned("constrained_scene_edit")
    (solution,) = document.solutions
    edit = [s for s in solution.segments if isinstance(s, SceneChangeSegment)]
    assert {s.stage for s in edit} == {"modify planning scene"}
    assert [s.scene_change.kind for s in edit] == ["add_object", "attach", "allow_collisions"]
