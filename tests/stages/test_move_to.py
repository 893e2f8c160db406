"""MoveTo on the Panda: MTC's test_move_to, backward planning, physics properties, bad input."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from taskc.core import Direction, Task
from taskc.errors import InitError
from taskc.scene import AttachedObject, Box, CollisionObject, PlanningScene, Sphere
from taskc.solvers.factory import make_solver
from taskc.solvers.joint_interpolation import JointInterpolationSolver
from taskc.stages.connect import Connect
from taskc.stages.frames import FramePose, IKFrame
from taskc.stages.move_to import MoveTo, PointGoal

from ._motion_helpers import (
    TAU,
    FixedScene,
    assert_chain_joins,
    at,
    make_task,
    motions,
    panda,
    physics_problems,
)

GROUP = "panda_arm"


def extended() -> PlanningScene:
    robot = panda()
    return PlanningScene(robot, robot.state("extended"))


def ready_scene(scene: PlanningScene) -> PlanningScene:
    return scene.with_state(panda().state("ready", base=scene.q))


def with_sphere(scene: PlanningScene) -> PlanningScene:
    """MTC's attached sphere: r 0.01 at z 0.2 on panda_hand, with a subframe."""
    sphere = CollisionObject(
        "attached_object", Sphere(0.01), at(0, 0, 0.2), {"subframe": at(0, 0, 0.05)}
    )
    return scene.with_attached(AttachedObject(sphere, "panda_hand"))


def plan_one(stage: MoveTo, scene: PlanningScene) -> Task:
    task = make_task(scene, stage)
    assert task.plan(), [f.comment for f in stage.failures]
    assert task.num_solutions == 1
    return task


def joint_planner() -> JointInterpolationSolver:
    return JointInterpolationSolver()


# -- MTC test_move_to: each goal type gives exactly one solution -----------------------------------


def test_named_goal() -> None:
    task = plan_one(MoveTo("move", planner=joint_planner(), group=GROUP, goal="ready"), extended())
    [motion] = motions(task.solutions[0])
    assert np.allclose(motion.end.scene.q, panda().state("ready"))


@pytest.mark.parametrize(
    "goal",
    [
        {"panda_joint1": TAU / 8, "panda_joint2": TAU / 8},
        ["extended", {"panda_joint1": TAU / 8, "panda_joint2": TAU / 8}],  # MTC's diff RobotState
    ],
)
def test_joint_goal(goal: object) -> None:
    task = plan_one(MoveTo("move", planner=joint_planner(), group=GROUP, goal=goal), extended())  # type: ignore[arg-type]
    q = motions(task.solutions[0])[0].end.scene.q
    assert q[0] == pytest.approx(TAU / 8) and q[1] == pytest.approx(TAU / 8)


def test_point_goal_keeps_the_orientation() -> None:
    scene = extended()
    target = ready_scene(scene).frame_pose("panda_link8").translation
    stage = MoveTo(
        "move", planner=joint_planner(), group=GROUP, goal=PointGoal("world", tuple(target))
    )
    end = motions(plan_one(stage, scene).solutions[0])[0].end.scene
    reached = end.frame_pose("panda_link8")
    assert np.linalg.norm(reached.translation - target) < 1e-3
    start_rotation = scene.frame_pose("panda_link8").rotation
    assert np.linalg.norm(pin.log3(start_rotation.T @ reached.rotation)) < 1e-2


@pytest.mark.parametrize(
    ("ik_frame", "frame", "attach"),
    [
        (None, "panda_link8", False),
        ("panda_hand", "panda_hand", False),
        ("attached_object", "attached_object", True),
        ("attached_object/subframe", "attached_object/subframe", True),
    ],
)
def test_pose_goal_for_the_ik_frame(ik_frame: str | None, frame: str, attach: bool) -> None:
    scene = with_sphere(extended()) if attach else extended()
    target = ready_scene(scene).frame_pose(frame)
    stage = MoveTo(
        "move",
        planner=joint_planner(),
        group=GROUP,
        goal=FramePose("world", target),
        ik_frame=ik_frame,
    )
    task = plan_one(stage, scene)
    [motion] = motions(task.solutions[0])
    reached = motion.end.scene.frame_pose(frame)
    assert np.linalg.norm(reached.translation - target.translation) < 1e-3
    assert np.linalg.norm(pin.log3(target.rotation.T @ reached.rotation)) < 1e-2
    names = [m.name for m in motion.markers]
    assert "target frame" in names and "ik frame" in names


def test_goal_relative_to_an_object_and_an_offset_ik_frame() -> None:
    scene = extended().with_object(
        CollisionObject("marker", Box((0.01, 0.01, 0.01)), at(0.4, 0.2, 0.4))
    )
    goal = FramePose("marker", pin.SE3(np.diag([1.0, -1.0, -1.0]), np.zeros(3)))
    stage = MoveTo(
        "move",
        planner=joint_planner(),
        group=GROUP,
        goal=goal,
        ik_frame=IKFrame("panda_link8", at(0, 0, 0.2)),
    )
    end = motions(plan_one(stage, scene).solutions[0])[0].end.scene
    reached = end.frame_pose("panda_link8") * at(0, 0, 0.2)
    assert np.linalg.norm(reached.translation - np.array([0.4, 0.2, 0.4])) < 1e-3


# -- backward planning -----------------------------------------------------------------------------


def test_backward_plans_from_the_end_and_runs_forward_in_time() -> None:
    end = extended()
    stage = MoveTo(
        "move", planner=joint_planner(), group=GROUP, goal="ready", direction=Direction.BACKWARD
    )
    task = make_task(None, stage, end=end)
    assert task.plan()
    [motion] = motions(task.solutions[0])
    traj = motion.trajectory
    assert np.array_equal(motion.end.scene.q, end.q)  # the given end state
    assert np.allclose(motion.start.scene.q, panda().state("ready"))  # the goal is the new start
    assert np.array_equal(traj.positions[-1], end.q[:7])
    assert_chain_joins(task.solutions[0])
    assert physics_problems(end, traj) == []


def test_backward_stage_joins_its_neighbours_exactly() -> None:
    robot = panda()
    start = PlanningScene(robot, robot.state({"panda_joint1": 0.5}, base=robot.state("ready")))
    goal = robot.state({"panda_joint1": -0.3, "panda_joint4": -1.8}, base=robot.state("ready"))
    connect = Connect("connect", planners={GROUP: joint_planner()})
    move = MoveTo("move", planner=joint_planner(), group=GROUP, goal=robot.values(goal, GROUP))
    task = make_task(start, connect, move, end=extended())
    assert task.plan()
    assert move.direction is Direction.BACKWARD
    first, second = motions(task.solutions[0])
    assert_chain_joins(task.solutions[0])
    assert np.array_equal(first.trajectory.positions[-1], second.trajectory.positions[0])
    assert first.end is not None and second.start is not None
    assert np.array_equal(first.end.scene.q, second.start.scene.q)


# -- properties on random goals --------------------------------------------------------------------


def box_world() -> PlanningScene:
    robot = panda()
    objects = [
        CollisionObject("table", Box((1.2, 1.2, 0.05)), at(0.3, 0.0, -0.03)),
        CollisionObject("obstacle", Box((0.15, 0.15, 0.5)), at(0.5, 0.0, 0.25)),
    ]
    return PlanningScene(robot, robot.state("ready"), objects)


def random_valid_state(scene: PlanningScene, rng: np.random.Generator) -> np.ndarray:
    robot = panda()
    while True:
        q = robot.random_state(rng, GROUP, base=scene.q)
        if scene.is_valid(q):
            return q


@settings(
    max_examples=12, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow]
)
@given(seed=st.integers(0, 10_000), backward=st.booleans())
def test_random_goals_give_valid_trajectories(seed: int, backward: bool) -> None:
    rng = np.random.default_rng(seed)
    scene = box_world()
    a, b = random_valid_state(scene, rng), random_valid_state(scene, rng)
    start = scene.with_state(a)
    planner = make_solver("ompl", {"ompl": "RRTConnect"})
    goal = panda().values(b, GROUP)
    direction = Direction.BACKWARD if backward else Direction.FORWARD
    stage = MoveTo(
        "move", planner=planner, group=GROUP, goal=goal, direction=direction, timeout=2.0
    )
    task = (
        make_task(None, stage, end=start, seed=seed)
        if backward
        else make_task(start, stage, seed=seed)
    )
    if not task.plan():
        assert stage.failures and stage.failures[0].comment  # a failure says why
        return
    [motion] = motions(task.solutions[0])
    assert motion.start is not None
    assert physics_problems(motion.start.scene, motion.trajectory) == []
    assert_chain_joins(task.solutions[0])


# -- bad input -------------------------------------------------------------------------------------


def failure_comments(stage: MoveTo, scene: PlanningScene) -> list[str]:
    task = make_task(scene, stage)
    assert not task.plan()
    return [f.comment for f in stage.failures]


def test_unknown_named_state_is_a_clear_failure() -> None:
    stage = MoveTo("move", planner=joint_planner(), group=GROUP, goal="raedy")
    assert failure_comments(stage, extended()) == [
        "unknown named state 'raedy' (did you mean 'ready'?)"
    ]


def test_goal_outside_joint_limits_is_a_clear_failure() -> None:
    stage = MoveTo("move", planner=joint_planner(), group=GROUP, goal={"panda_joint4": 0.5})
    assert failure_comments(stage, extended()) == [
        "Waypoint is out of bounds: goal panda_joint4 = 0.5 is outside its limits [-3.072, -0.0698]"
    ]


def test_joint_of_another_group_is_a_clear_failure() -> None:
    stage = MoveTo("move", planner=joint_planner(), group=GROUP, goal="open")
    [comment] = failure_comments(stage, extended())
    assert comment.startswith("goal joint 'panda_finger_joint1' is not part of group 'panda_arm'")


def test_with_a_known_robot_bad_goals_are_init_errors_all_at_once() -> None:
    task = make_task(
        extended(),
        MoveTo("a", planner=joint_planner(), group=GROUP, goal="raedy"),
        MoveTo("b", planner=joint_planner(), group=GROUP, goal={"panda_joint4": 0.5}),
        MoveTo("c", planner=joint_planner(), group="panda_armm", goal="ready"),
    )
    task.robot = panda()  # type: ignore[attr-defined]
    with pytest.raises(InitError) as info:
        task.init()
    text = str(info.value)
    assert "unknown named state 'raedy' (did you mean 'ready'?)" in text
    # A goal outside the limits is no init error: the stage fails when it plans (MTC).
    assert "outside its limits" not in text
    assert "unknown group 'panda_armm' (did you mean 'panda_arm'?)" in text


def test_missing_goal_is_an_init_error() -> None:
    task = make_task(extended(), MoveTo("move", planner=joint_planner(), group=GROUP))
    with pytest.raises(InitError, match="goal is undefined"):
        task.init()


def test_goal_in_collision_names_the_pair() -> None:
    scene = extended()
    blocker = CollisionObject(
        "blocker", Box((0.2, 0.2, 0.2)), ready_scene(scene).frame_pose("panda_hand")
    )
    stage = MoveTo("move", planner=joint_planner(), group=GROUP, goal="ready")
    [comment] = failure_comments(stage, scene.with_object(blocker))
    assert comment.startswith(
        "joint_interpolation to named state 'ready' failed: goal state is in collision: "
    )
    assert "blocker" in comment
    assert any(m.kind == "contact" for m in stage.failures[0].markers)


def test_group_is_inherited_from_the_parent() -> None:
    stage = MoveTo("move", planner=joint_planner(), goal="ready")
    task = Task("t", [FixedScene("start", extended()), stage])
    task.set_property("group", GROUP)
    assert task.plan()
    assert stage.properties["group"] == GROUP


@pytest.mark.parametrize(
    ("goal", "ik_frame", "message"),
    [
        (
            FramePose("world"),
            "panda_hnd",
            "ik_frame: unknown frame 'panda_hnd' (did you mean 'panda_hand'?)",
        ),
        (
            FramePose("panda_hnd"),
            None,
            "goal: unknown frame 'panda_hnd' (did you mean 'panda_hand'?)",
        ),
    ],
)
def test_unknown_frames_are_named(goal: FramePose, ik_frame: str | None, message: str) -> None:
    stage = MoveTo("move", planner=joint_planner(), group=GROUP, goal=goal, ik_frame=ik_frame)
    assert failure_comments(stage, extended()) == [message]


def test_group_without_tip_needs_an_ik_frame() -> None:
    stage = MoveTo("move", planner=joint_planner(), group="hand", goal=FramePose("world"))
    [comment] = failure_comments(stage, extended())
    assert comment.startswith("group 'hand' is no chain and has no tip link: set ik_frame")
