"""Connect on the Panda: MTC's compatibility and Cartesian-branch tests, merging, properties."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from taskc.check.replay import check_document
from taskc.core import InterfaceState, SolutionSequence
from taskc.errors import InitError
from taskc.record.export import export_solutions, robot_reference
from taskc.scene import Box, CollisionObject, PlanningScene
from taskc.solvers.cartesian import CartesianSolver
from taskc.solvers.factory import make_solver
from taskc.solvers.joint_interpolation import JointInterpolationSolver
from taskc.stages.connect import DEVIATION_MESSAGE, Connect
from taskc.stages.move_relative import MoveRelative, Twist
from taskc.stages.move_to import MoveTo

from ._motion_helpers import (
    FixedScene,
    assert_chain_joins,
    at,
    make_task,
    motions,
    panda,
    physics_problems,
)

ARM = "panda_arm"


def ready() -> PlanningScene:
    robot = panda()
    return PlanningScene(robot, robot.state("ready"))


def ompl():
    return make_solver("ompl", {"ompl": "RRTConnect"})


def states(a: PlanningScene, b: PlanningScene) -> tuple[InterfaceState, InterfaceState]:
    return InterfaceState(a), InterfaceState(b)


# -- MTC test_stage.cpp Connect.compatible ---------------------------------------------------------


def test_compatible_follows_mtc() -> None:
    connect = Connect("connect", planners={ARM: JointInterpolationSolver()})
    base = ready()
    box = CollisionObject("box", Box((0.05, 0.05, 0.05)), at(0.5, 0.3, 0.3))
    with_box = base.with_object(box)
    assert connect.compatible(*states(base, base))
    moved = with_box.move_object("box", at(0.6, 0.3, 0.3))
    assert not connect.compatible(*states(with_box, moved))
    assert connect.compatible(*states(with_box, base.with_object(box)))
    held = with_box.attach("box", "panda_hand")
    assert not connect.compatible(*states(with_box, held))
    assert connect.compatible(*states(held, with_box.attach("box", "panda_hand")))
    shifted = with_box.move_object("box", at(0.5, 0.3, 0.35)).attach("box", "panda_hand")
    assert not connect.compatible(*states(held, shifted))
    # incompatible pairs are not silently dropped: counted, with a reason each
    assert connect.num_skipped_pairs == 3
    reasons = [f.comment for f in connect.failures]
    assert (
        reasons[0]
        == "skipped: object 'box' is at different poses at the start and the end (0.1 m apart)"
    )
    assert reasons[1] == (
        "skipped: object 'box' is in the world at the start but is attached to the robot at the end"
    )
    assert reasons[2] == "skipped: object 'box' is held at different poses at the start and the end"


def test_joints_outside_the_planned_groups_must_agree() -> None:
    connect = Connect("connect", planners={ARM: JointInterpolationSolver()})
    base = ready()
    opened = base.with_state(panda().state("open", base=base.q))
    assert not connect.compatible(*states(base, opened))
    assert connect.failures[0].comment.startswith(
        "skipped: joint panda_finger_joint1 differs (0 vs 0.035)"
    )
    nudged = base.with_state(panda().state({"panda_finger_joint1": 5e-5}, base=base.q))
    assert connect.compatible(*states(base, nudged))  # within MTC's 1e-4
    both = Connect(
        "connect", planners={ARM: JointInterpolationSolver(), "hand": JointInterpolationSolver()}
    )
    assert both.compatible(*states(base, opened))


def test_skipped_pairs_are_visible_after_planning() -> None:
    base = ready()
    end = base.with_object(CollisionObject("box", Box((0.05, 0.05, 0.05)), at(0.5, 0.3, 0.3)))
    connect = Connect("connect", planners={ARM: JointInterpolationSolver()})
    task = make_task(base, connect, end=end)
    assert not task.plan()
    assert connect.num_skipped_pairs == 1
    assert "box" in task.explain_failure() or "box" in connect.failures[0].comment


# -- MTC test_move_to.cpp Panda.connectCartesianBranchesFails --------------------------------------


def test_connect_cartesian_branches_fails() -> None:
    robot = panda()
    goal = dict(
        zip(
            robot.groups[ARM].joint_names, (2.72, 0.78, -2.63, -2.35, 0.36, 1.57, 0.48), strict=True
        )
    )
    end = PlanningScene(robot, robot.state(goal, base=robot.state("ready")))
    connect = Connect("connect", planners={ARM: CartesianSolver()})
    task = make_task(ready(), connect, end=end)
    assert not task.plan()
    assert connect.failures[0].comment.startswith(DEVIATION_MESSAGE)


# -- several groups --------------------------------------------------------------------------------


def arm_and_hand_goal() -> PlanningScene:
    robot = panda()
    return PlanningScene(robot, robot.state(["extended", "open"], base=robot.state("ready")))


def test_two_groups_are_merged_into_one_trajectory() -> None:
    start, end = ready(), arm_and_hand_goal()
    connect = Connect("connect", planners={ARM: ompl(), "hand": JointInterpolationSolver()})
    task = make_task(start, connect, end=end)
    assert task.plan(), task.explain_failure()
    [motion] = motions(task.solutions[0])
    assert motion.comment == "merged panda_arm+hand"
    assert motion.trajectory.joint_names == (
        *panda().groups[ARM].joint_names,
        "panda_finger_joint1",
    )
    assert physics_problems(start, motion.trajectory) == []
    assert_chain_joins(task.solutions[0])


def test_sequential_mode_keeps_one_sub_trajectory_per_group() -> None:
    start, end = ready(), arm_and_hand_goal()
    connect = Connect(
        "connect",
        planners={ARM: ompl(), "hand": JointInterpolationSolver()},
        merge_mode="sequential",
    )
    task = make_task(start, connect, end=end)
    assert task.plan()
    [solution] = connect.solutions
    assert isinstance(solution, SolutionSequence)
    arm, hand = solution.solutions
    assert arm.trajectory.joint_names == panda().groups[ARM].joint_names
    assert hand.trajectory.joint_names == ("panda_finger_joint1",)
    assert np.array_equal(arm.end.scene.q, hand.start.scene.q)
    assert_chain_joins(task.solutions[0])
    assert solution.cost == pytest.approx(sum(s.cost for s in solution.solutions))


def test_overlapping_groups_are_not_merged() -> None:
    start, end = ready(), arm_and_hand_goal()
    connect = Connect(
        "connect",
        planners={"arm_and_hand": JointInterpolationSolver(), ARM: JointInterpolationSolver()},
    )
    task = make_task(start, connect, end=end)
    assert task.plan(), task.explain_failure()
    [solution] = connect.solutions
    assert isinstance(solution, SolutionSequence)
    assert solution.comment.startswith("overlapping joints: panda_joint1")


# -- properties on random pairs --------------------------------------------------------------------


def box_world() -> PlanningScene:
    robot = panda()
    objects = [
        CollisionObject("table", Box((1.2, 1.2, 0.05)), at(0.3, 0.0, -0.03)),
        CollisionObject("obstacle", Box((0.15, 0.15, 0.5)), at(0.5, 0.0, 0.25)),
    ]
    return PlanningScene(robot, robot.state("ready"), objects)


def random_valid(scene: PlanningScene, rng: np.random.Generator) -> PlanningScene:
    while True:
        q = panda().random_state(rng, ARM, base=scene.q)
        if scene.is_valid(q):
            return scene.with_state(q)


@settings(
    max_examples=12, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow]
)
@given(seed=st.integers(0, 10_000))
def test_random_connections_are_valid_and_join_exactly(seed: int) -> None:
    rng = np.random.default_rng(seed)
    scene = box_world()
    start, end = random_valid(scene, rng), random_valid(scene, rng)
    connect = Connect("connect", planners={ARM: ompl()}, timeout=2.0)
    task = make_task(start, connect, end=end, seed=seed)
    if not task.plan():
        assert connect.failures and connect.failures[0].comment
        return
    [motion] = motions(task.solutions[0])
    assert physics_problems(start, motion.trajectory) == []
    assert np.array_equal(motion.trajectory.positions[-1], end.q[:7])
    assert_chain_joins(task.solutions[0])


# -- bad input -------------------------------------------------------------------------------------


def test_init_errors() -> None:
    task = make_task(ready(), Connect("a", planners={}), end=ready())
    with pytest.raises(InitError, match="planners is empty"):
        task.init()
    task = make_task(
        ready(), Connect("b", planners={"panda_armm": JointInterpolationSolver()}), end=ready()
    )
    task.robot = panda()  # type: ignore[attr-defined]
    with pytest.raises(
        InitError, match=r"unknown group 'panda_armm' \(did you mean 'panda_arm'\?\)"
    ):
        task.init()


def test_unknown_group_without_a_robot_is_a_failure() -> None:
    connect = Connect("c", planners={"panda_armm": JointInterpolationSolver()})
    task = make_task(ready(), connect, end=ready())
    assert not task.plan()
    assert connect.failures[0].comment == "unknown group 'panda_armm' (did you mean 'panda_arm'?)"


def test_chain_with_backward_stages_replays_cleanly() -> None:
    """Forward, connect, backward and generator stages: the exported solution passes a replay."""
    robot = panda()
    table = CollisionObject("table", Box((1.2, 1.2, 0.05)), at(0.3, 0, -0.03))
    start = PlanningScene(robot, robot.state(["ready", "close"]), [table])
    grasp = robot.state([{"panda_joint1": 0.8, "panda_joint4": -2.0}, "open"], base=start.q)
    cartesian = CartesianSolver()
    task = make_task(
        start,
        MoveTo("open hand", planner=JointInterpolationSolver(), group="hand", goal="open"),
        Connect("move to grasp", planners={ARM: ompl(), "hand": JointInterpolationSolver()}),
        MoveRelative(
            "approach",
            planner=cartesian,
            group=ARM,
            direction=Twist("panda_hand", linear=(0, 0, 1)),
            distance=(0.05, 0.1),
        ),
        FixedScene("grasp", start.with_state(grasp)),
        MoveRelative(
            "lift", planner=cartesian, group=ARM, direction=Twist("world", linear=(0, 0, 0.05))
        ),
    )
    assert task.plan(), task.explain_failure()
    assert task.find_child("approach").direction.value == "backward"
    document = export_solutions(
        task,
        robot,
        start,
        task_name="chain",
        seed=0,
        robot_ref=robot_reference(robot, "."),
        planning_time_s=task.planning_time,
    )
    report = check_document(document)
    assert report.findings == []
    assert report.solutions[0].trajectory_segments == 4
