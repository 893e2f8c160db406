"""ComputeIK on the Panda and the testbot: MTC's init checks, reached targets, costs, failures."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pinocchio as pin
import pytest

from taskc.core import Task
from taskc.errors import InitError
from taskc.robot import RobotModel, solution_distance
from taskc.scene import Box, CollisionObject, PlanningScene, Sphere
from taskc.stages.compute_ik import ComputeIK
from taskc.stages.current_state import CurrentState
from taskc.stages.frames import FramePose, IKFrame
from taskc.stages.generate_grasp_pose import GenerateGraspPose
from taskc.stages.generate_pose import GeneratePose
from taskc.testing import ConnectMockup

from .conftest import at

POSITION_TOL = 1e-4
ROTATION_TOL = 1e-3


def _ik_task(scene: PlanningScene, ik: ComputeIK, seed: int = 0) -> Task:
    return Task("t", [CurrentState("current state", scene), ConnectMockup(), ik], seed=seed)


def _assert_reached(
    robot: RobotModel, q: np.ndarray, link: str, offset: pin.SE3, target: pin.SE3
) -> None:
    reached = robot.fk(q, link) * offset
    error = reached.actInv(target)
    assert np.linalg.norm(error.translation) < POSITION_TOL
    assert np.linalg.norm(pin.log3(error.rotation)) < ROTATION_TOL


def _solutions_states(ik: ComputeIK) -> list[np.ndarray]:
    return [np.array(s.end.scene.q) for s in ik.solutions]  # type: ignore[union-attr]


@pytest.mark.parametrize(
    ("props", "error"),
    [
        ({}, None),
        ({"eef": "undefined"}, "unknown end effector 'undefined'"),
        ({"eef": "hand"}, None),
        ({"group": "undefined"}, "unknown group 'undefined'"),
        ({"group": "panda_arm"}, None),
    ],
)
def test_init_validates_eef_and_group(
    pick_scene: PlanningScene, props: dict[str, str], error: str | None
) -> None:
    # MTC ComputeIK.init: checked when set (here: when the task knows its robot).
    gen = GeneratePose("pose", "current state", pose=FramePose("panda_link8"))
    task = _ik_task(pick_scene, ComputeIK("IK", gen, **props))  # type: ignore[arg-type]
    task.robot = pick_scene.robot  # type: ignore[attr-defined]
    if error is None:
        task.init()
    else:
        with pytest.raises(InitError, match=error):
            task.init()


def test_defaults() -> None:
    ik = ComputeIK()
    p = ik.properties
    assert ik.name == "IK"
    assert p.get("max_ik_solutions") == 1
    assert p.get("min_solution_distance") == 0.1
    assert p.get("ignore_collisions") is False
    assert p.property("target_pose").init_sources == ("interface",)
    assert p.property("eef").init_sources == ("parent", "interface")
    assert p.property("ik_frame").init_sources == ("parent", "interface")
    assert p.property("group").init_sources == ("parent",)
    assert p.property("max_ik_solutions").init_sources == ("parent",)


def test_ik_solutions_reach_their_target_collision_free(pick_scene: PlanningScene) -> None:
    # MTC's compute_ik demo: a pose 0.2 m along panda_link8's z axis, 4 solutions.
    gen = GeneratePose("pose", "current state", pose=FramePose("panda_link8", at(0, 0, 0.2)))
    ik = ComputeIK("IK", gen, group="panda_arm", max_ik_solutions=4)
    task = _ik_task(pick_scene, ik)
    assert task.plan()
    robot = pick_scene.robot
    target = pick_scene.frame_pose("panda_link8") * at(0, 0, 0.2)
    seed = np.array(pick_scene.q)
    columns = robot.group("panda_arm").joint_indices  # type: ignore[attr-defined]
    states = _solutions_states(ik)
    assert 1 <= len(states) <= 4
    for solution, q in zip(ik.solutions, states, strict=True):
        _assert_reached(robot, q, "panda_link8", pin.SE3.Identity(), target)  # type: ignore[arg-type]
        assert pick_scene.with_state(q).is_valid()
        assert robot.within_limits(q)  # type: ignore[attr-defined]
        assert solution.cost == pytest.approx(solution_distance(q[columns], seed[columns]))
        [marker] = solution.markers
        assert marker.kind == "ik_target" and marker.data["failed"] is False
        assert np.allclose(marker.data["pose"][:3], target.translation)
    for a in range(len(states)):
        for b in range(a):
            assert solution_distance(states[a], states[b]) >= 0.1
    assert task.num_solutions == len(states)


def test_cost_adds_upstream_cost_and_distance_to_default_pose(pick_scene: PlanningScene) -> None:
    gen = GeneratePose(
        "pose", "current state", pose=FramePose("panda_link8", at(0, 0, 0.1)), cost_term=2.5
    )
    ik = ComputeIK("IK", gen, eef="hand", default_pose="extended")
    assert _ik_task(pick_scene, ik).plan()
    [solution] = ik.solutions
    robot = pick_scene.robot
    q = np.array(solution.end.scene.q)  # type: ignore[union-attr]
    ref = robot.state("extended", base=np.array(pick_scene.q))  # type: ignore[attr-defined]
    columns = robot.group("panda_arm").joint_indices  # type: ignore[attr-defined]
    assert solution.cost == pytest.approx(2.5 + solution_distance(q[columns], ref[columns]))


def test_first_seed_is_the_current_state(pick_scene: PlanningScene) -> None:
    # The current pose itself: the seed solves it at once, cost 0.
    gen = GeneratePose("pose", "current state", pose=FramePose("panda_link8"))
    ik = ComputeIK("IK", gen, eef="hand")
    assert _ik_task(pick_scene, ik).plan()
    [solution] = ik.solutions
    assert solution.cost == pytest.approx(0.0, abs=1e-6)


def test_grasp_pose_ik_pipeline(pick_scene: PlanningScene, grasp_frame: IKFrame) -> None:
    # The pick_place demo's "grasp pose IK": 24 candidates about the object.
    gen = GenerateGraspPose(
        "generate grasp pose",
        "current state",
        angle_delta=math.pi / 12,
    )
    ik = ComputeIK("grasp pose IK", gen, max_ik_solutions=2, min_solution_distance=1.0)
    task = _ik_task(pick_scene, ik)
    for key, value in {
        "eef": "hand",
        "object": "object",
        "pregrasp": "open",
        "ik_frame": grasp_frame,
        "group": "panda_arm",
    }.items():
        task.set_property(key, value)
    assert task.plan()
    assert gen.num_solutions == 24
    assert ik.num_solutions + len(ik.failures) >= 24
    robot = pick_scene.robot
    for solution in ik.solutions:
        state = solution.end
        assert state is not None
        upstream = state.scene
        [marker] = solution.markers
        target = pin.XYZQUATToSE3(np.array(marker.data["pose"]))
        angle = float(solution.comment.split()[1])
        expected = pick_scene.frame_pose("object") * pin.SE3(
            pin.utils.rotate("z", angle), np.zeros(3)
        )
        assert np.allclose(target.homogeneous, expected.homogeneous, atol=1e-3)
        _assert_reached(robot, np.array(upstream.q), "panda_link8", grasp_frame.offset, target)  # type: ignore[arg-type]
        assert upstream.is_valid()
    for failure in ik.failures:
        assert failure.comment.startswith("angle ")
        assert failure.comment.endswith("no IK found") or "Collision between" in failure.comment


def test_eef_in_collision_names_the_pair(pick_scene: PlanningScene) -> None:
    # A target inside a table: the pre-check fails before any IK.
    robot = pick_scene.robot
    hand = pick_scene.frame_pose("panda_link8")
    table = CollisionObject("table", Box((0.2, 0.2, 0.05)), at(*(hand.translation - [0, 0, 0.2])))
    scene = PlanningScene(robot, pick_scene.q, [table])
    gen = GeneratePose("pose", "current state", pose=FramePose("panda_link8", at(0, 0, 0.2)))
    ik = ComputeIK("IK", gen, eef="hand")
    assert not _ik_task(scene, ik).plan()
    [failure] = ik.failures
    assert failure.comment.startswith("eef in collision: ")
    assert "panda_hand – table" in failure.comment
    kinds = {m.kind for m in failure.markers}
    assert kinds == {"ik_target", "collision"}
    [target] = [m for m in failure.markers if m.kind == "ik_target"]
    assert target.data["failed"] is True
    assert ("panda_hand", "table") in {
        tuple(m.data["pair"]) for m in failure.markers if m.kind == "collision"
    }


def test_ignore_collisions_skips_the_eef_check(pick_scene: PlanningScene) -> None:
    robot = pick_scene.robot
    hand = pick_scene.frame_pose("panda_link8")
    table = CollisionObject("table", Box((0.2, 0.2, 0.05)), at(*(hand.translation - [0, 0, 0.2])))
    scene = PlanningScene(robot, pick_scene.q, [table])
    gen = GeneratePose("pose", "current state", pose=FramePose("panda_link8", at(0, 0, 0.2)))
    ik = ComputeIK("IK", gen, eef="hand", ignore_collisions=True)
    assert _ik_task(scene, ik).plan()
    assert ik.num_solutions == 1
    assert not ik.solutions[0].end.scene.is_valid()  # type: ignore[union-attr]


def test_no_ik_found_for_an_unreachable_target(pick_scene: PlanningScene) -> None:
    gen = GeneratePose("pose", "current state", pose=FramePose("world", at(2.0, 0.0, 0.5)))
    ik = ComputeIK("IK", gen, eef="hand", timeout=0.02)
    assert not _ik_task(pick_scene, ik).plan()
    [failure] = ik.failures
    assert failure.comment == "no IK found"
    [marker] = failure.markers
    assert marker.kind == "ik_target" and marker.data["failed"] is True
    assert marker.data["pose"][:3] == pytest.approx([2.0, 0.0, 0.5])


def test_failure_comments_explain(pick_scene: PlanningScene) -> None:
    gen = GeneratePose("pose", "current state", pose=FramePose("panda_link8"))
    cases = [
        (ComputeIK("IK", gen), "neither eef nor group is defined"),
        (
            ComputeIK(
                "IK",
                GeneratePose("p", "current state", pose=FramePose("panda_link8")),
                eef="hand",
                target_pose=FramePose("nowhere"),
            ),
            "unknown reference frame for target pose: 'nowhere'",
        ),
        (
            ComputeIK(
                "IK",
                GeneratePose("p", "current state", pose=FramePose("panda_link8")),
                eef="hand",
                ik_frame="panda_lnk8",
            ),
            "ik frame unknown in robot: unknown frame 'panda_lnk8'",
        ),
    ]
    for ik, expected in cases:
        assert not _ik_task(pick_scene, ik).plan()
        [failure] = ik.failures
        assert failure.comment.startswith(expected), failure.comment


def test_ik_frame_may_be_an_attached_object(panda: RobotModel) -> None:
    q = panda.state(["ready", "open"])
    tcp = panda.fk(q, "tcp")
    scene = PlanningScene(panda, q, [CollisionObject("ball", Sphere(0.01), tcp)])
    scene = scene.attach("ball", "panda_link8", panda.end_effectors["hand"].links)
    target = at(0.45, 0.1, 0.35) * pin.SE3(pin.utils.rotate("x", math.pi), np.zeros(3))
    gen = GeneratePose("pose", "current state", pose=FramePose("world", target))
    ik = ComputeIK("IK", gen, group="panda_arm", ik_frame=IKFrame("ball"), max_ik_solutions=2)
    assert _ik_task(scene, ik).plan()
    for q_ik in _solutions_states(ik):
        reached = scene.with_state(q_ik).frame_pose("ball")
        assert np.linalg.norm(reached.actInv(target).translation) < POSITION_TOL
        assert np.linalg.norm(pin.log3(reached.actInv(target).rotation)) < ROTATION_TOL


def test_testbot_ik_reaches_a_reachable_pose(testbot: RobotModel) -> None:
    scene = PlanningScene(testbot, testbot.state(["home", "open"]))
    target = testbot.fk(testbot.state("side"), "flange")
    gen = GeneratePose("pose", "current state", pose=FramePose("world", target))
    ik = ComputeIK("IK", gen, eef="gripper", max_ik_solutions=3)
    assert _ik_task(scene, ik).plan()
    for q in _solutions_states(ik):
        _assert_reached(testbot, q, "flange", pin.SE3.Identity(), target)
        assert scene.with_state(q).is_valid()


def test_same_seed_same_solutions(pick_scene: PlanningScene) -> None:
    def run(seed: int) -> list[list[float]]:
        gen = GeneratePose("pose", "current state", pose=FramePose("world", at(0.4, 0.2, 0.4)))
        ik = ComputeIK(
            "IK", gen, eef="hand", max_ik_solutions=3, min_solution_distance=0.5, timeout=2.0
        )
        _ik_task(pick_scene, ik, seed).plan()
        return [list(q) for q in _solutions_states(ik)]

    first = run(7)
    assert len(first) == 3 and first == run(7)


def test_kept_solutions_are_min_solution_distance_apart(pick_scene: PlanningScene) -> None:
    def gaps(distance: float) -> list[float]:
        gen = GeneratePose("pose", "current state", pose=FramePose("world", at(0.4, 0.2, 0.4)))
        ik = ComputeIK(
            "IK", gen, eef="hand", max_ik_solutions=6, min_solution_distance=distance, timeout=2.0
        )
        _ik_task(pick_scene, ik).plan()
        arm = pick_scene.robot.group("panda_arm").joint_indices
        states = [q[arm] for q in _solutions_states(ik)]
        assert len(states) >= 2
        return [solution_distance(a, b) for a, b in itertools.combinations(states, 2)]

    assert min(gaps(3.0)) >= 3.0
    assert min(gaps(0.1)) < 3.0  # so the larger distance is what keeps them apart


def test_forwarded_properties_reach_the_ik_state(pick_scene: PlanningScene) -> None:
    gen = GenerateGraspPose(
        "gen",
        "current state",
        eef="hand",
        object="object",
        pregrasp="open",
        grasp="close",
        angle_delta=math.pi,
    )
    ik = ComputeIK(
        "IK",
        gen,
        eef="hand",
        forward_properties=["grasp", "pregrasp"],
        ik_frame=IKFrame("tcp"),
        ignore_collisions=True,
    )
    assert _ik_task(pick_scene, ik).plan()
    assert ik.solutions
    for solution in ik.solutions:
        assert solution.end is not None
        assert solution.end.properties == {"grasp": "close", "pregrasp": "open"}


def test_colliding_ik_solutions_are_failures_naming_the_pair(pick_scene: PlanningScene) -> None:
    # A ball where the seed's IK solution puts panda_link5 (the start and the placed
    # hand are clear): that solution is a failure "Collision between ball – panda_link5".
    robot = pick_scene.robot
    ball = CollisionObject("ball", Sphere(0.03), at(0.119, 0.0, 0.547))
    scene = PlanningScene(robot, pick_scene.q, [ball])
    assert scene.is_valid()
    gen = GeneratePose("pose", "current state", pose=FramePose("panda_link8", at(0, 0, 0.1)))
    ik = ComputeIK("IK", gen, eef="hand", max_ik_solutions=2, timeout=0.1)
    _ik_task(scene, ik).plan()
    assert ik.failures, "the seed's solution collides"
    for failure in ik.failures:
        assert failure.comment.startswith("Collision between ")
        assert "ball – panda_link5" in failure.comment
        assert not failure.end.scene.is_valid()  # type: ignore[union-attr]
        assert "collision" in {m.kind for m in failure.markers}
    for q in _solutions_states(ik):
        assert scene.with_state(q).is_valid()


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_random_reachable_targets_are_reached_collision_free(
    pick_scene: PlanningScene, seed: int
) -> None:
    # Targets: the hand pose of random collision-free arm states; every spawned IK
    # solution must reach its target within tolerance and be collision-free.
    robot = pick_scene.robot
    rng = np.random.default_rng(seed)
    targets: list[pin.SE3] = []
    while len(targets) < 3:
        q = robot.random_state(rng, "panda_arm", base=np.array(pick_scene.q))  # type: ignore[attr-defined]
        if pick_scene.with_state(q).is_valid():
            targets.append(robot.fk(q, "panda_link8"))  # type: ignore[attr-defined]
    found = 0
    for target in targets:
        gen = GeneratePose("pose", "current state", pose=FramePose("world", target))
        ik = ComputeIK("IK", gen, eef="hand", max_ik_solutions=3, timeout=0.1)
        _ik_task(pick_scene, ik, seed).plan()
        found += ik.num_solutions
        for q in _solutions_states(ik):
            _assert_reached(robot, q, "panda_link8", pin.SE3.Identity(), target)  # type: ignore[arg-type]
            assert pick_scene.with_state(q).is_valid()
            assert robot.within_limits(q)  # type: ignore[attr-defined]
    assert found >= 3  # each target is reachable (its own random state solves it)
