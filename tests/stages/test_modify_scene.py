"""ModifyScene: MTC's rostest_mps outcomes, the edit order, backward inverses, ACM expansion."""

from __future__ import annotations

import pytest

from taskc.core import Direction, Task
from taskc.robot import RobotModel
from taskc.scene import Box, CollisionObject, PlanningScene
from taskc.stages.current_state import CurrentState
from taskc.stages.fixed_state import FixedState
from taskc.stages.modify_scene import Attach, Collisions, ModifyScene

from .conftest import at


@pytest.fixture()
def arm_box(testbot: RobotModel) -> CollisionObject:
    """A box around testbot's link2 at 'home' (z 0.3 .. 0.6)."""
    return CollisionObject("box", Box((0.1, 0.1, 0.1)), at(0.0, 0.0, 0.45))


@pytest.fixture()
def home(testbot: RobotModel) -> PlanningScene:
    return PlanningScene(testbot, testbot.state(["home", "open"]))


def _forward(scene: PlanningScene, stage: ModifyScene) -> Task:
    task = Task("t", [CurrentState("current state", scene), stage])
    task.plan()
    return task


def _backward(end_scene: PlanningScene, stage: ModifyScene) -> Task:
    task = Task("t", [stage, FixedState("end state", end_scene)])
    task.plan()
    return task


def _end(task: Task) -> PlanningScene:
    end = task.solutions[0].end
    assert end is not None
    return end.scene


def _start(task: Task) -> PlanningScene:
    start = task.solutions[0].start
    assert start is not None
    return start.scene


def test_adding_a_colliding_object_fails_naming_the_pair(
    home: PlanningScene, arm_box: CollisionObject
) -> None:
    # rostest_mps: addObject forward in collision makes planning fail.
    stage = ModifyScene("add box", add=[arm_box])
    task = _forward(home, stage)
    assert not task.plan()
    [failure] = stage.failures
    assert failure.comment == "in collision: box – link2"
    [marker] = failure.markers
    assert marker.kind == "collision" and marker.data["pair"] == ["box", "link2"]


def test_allowing_the_collision_fixes_it(home: PlanningScene, arm_box: CollisionObject) -> None:
    # rostest_mps: allowCollisions(box, [links]) fixes the colliding state.
    stage = ModifyScene(
        "add box", add={"box": arm_box}, allow_collisions=Collisions(("box",), ("link2",))
    )
    task = _forward(home, stage)
    assert task.num_solutions == 1
    scene = _end(task)
    assert "box" in scene.objects and scene.acm.allowed("box", "link2")
    assert scene.is_valid()


def test_allow_everything_for_an_object(home: PlanningScene, arm_box: CollisionObject) -> None:
    stage = ModifyScene("add box", add=[arm_box], allow_collisions={"object": "box"})
    assert _forward(home, stage).num_solutions == 1


def test_remove_forward_succeeds(home: PlanningScene, arm_box: CollisionObject) -> None:
    start = home.with_object(arm_box).allow("box", "link2")
    task = _forward(start, ModifyScene("remove box", remove="box"))
    assert task.num_solutions == 1
    assert "box" not in _end(task).objects and "box" in _start(task).objects


def test_add_backward_is_a_removal_before(home: PlanningScene, testbot: RobotModel) -> None:
    # rostest_mps: addObject backward: the start scene lacks the object, the end has it.
    block = CollisionObject("block", Box((0.05, 0.05, 0.05)), at(0.5, 0.5, 0.1))
    stage = ModifyScene("add block", add=[block], direction=Direction.BACKWARD)
    task = _backward(home.with_object(block), stage)
    assert task.num_solutions == 1
    assert "block" not in _start(task).objects and "block" in _end(task).objects


def test_remove_backward_fails(home: PlanningScene, arm_box: CollisionObject) -> None:
    stage = ModifyScene("remove box", remove="box", direction=Direction.BACKWARD)
    task = _backward(home, stage)
    assert not task.plan()
    assert stage.failures[0].comment == "cannot apply remove of 'box' backwards"


def test_move_forward_and_not_backward(home: PlanningScene) -> None:
    block = CollisionObject("block", Box((0.05, 0.05, 0.05)), at(0.5, 0.5, 0.1))
    task = _forward(
        home.with_object(block), ModifyScene("move", move={"block": at(0.5, -0.5, 0.1)})
    )
    assert list(_end(task).objects["block"].pose.translation) == [0.5, -0.5, 0.1]
    stage = ModifyScene("move", move={"block": at(0.5, -0.5, 0.1)}, direction=Direction.BACKWARD)
    assert not _backward(home.with_object(block), stage).plan()
    assert stage.failures[0].comment == "cannot apply move of 'block' backwards"


def test_attach_then_detach(home: PlanningScene, testbot: RobotModel) -> None:
    cube = CollisionObject("cube", Box((0.02, 0.02, 0.02)), testbot.fk(home.q, "tcp"))
    scene = home.with_object(cube)
    attach = ModifyScene(
        "grasp",
        allow_collisions=Collisions(("cube",), ("gripper",)),  # an end effector: its links
        attach=Attach(("cube",), "flange"),
    )
    task = _forward(scene, attach)
    held = _end(task)
    assert "cube" in held.attached and held.attached["cube"].link == "flange"
    assert held.acm.allowed("cube", "left_finger") and held.acm.allowed("cube", "palm")
    task = _forward(
        held, ModifyScene("release", detach="cube", forbid_collisions=("cube", "gripper"))
    )
    released = _end(task)
    assert "cube" in released.objects and not released.attached
    assert not released.acm.allowed("cube", "left_finger")


def test_attach_backward_is_a_detach_before(home: PlanningScene, testbot: RobotModel) -> None:
    cube = CollisionObject("cube", Box((0.02, 0.02, 0.02)), testbot.fk(home.q, "tcp"))
    held = home.with_object(cube).allow("cube", ["palm", "left_finger", "right_finger"])
    held = held.attach("cube", "flange")
    stage = ModifyScene(
        "grasp",
        allow_collisions=Collisions(("cube",), ("gripper",)),
        attach={"object": "cube", "link": "flange"},
        direction=Direction.BACKWARD,
    )
    task = _backward(held, stage)
    assert task.num_solutions == 1
    before = _start(task)
    assert "cube" in before.objects and not before.attached
    assert not before.acm.allowed("cube", "palm")  # allow undone: forbidden again


def test_add_and_attach_invert_in_reverse_order(home: PlanningScene, testbot: RobotModel) -> None:
    cube = CollisionObject("cube", Box((0.02, 0.02, 0.02)), testbot.fk(home.q, "tcp"))
    stage = ModifyScene(
        "spawn held cube",
        add=[cube],
        attach=("cube", "flange"),
        allow_collisions=("cube", "gripper"),
        direction=Direction.BACKWARD,
    )
    end = home.with_object(cube).allow_all("cube").attach("cube", "flange")
    task = _backward(end, stage)
    assert task.num_solutions == 1
    before = _start(task)
    assert "cube" not in before.objects and "cube" not in before.attached


def test_unknown_names_are_failures_with_the_closest_name(
    home: PlanningScene, arm_box: CollisionObject
) -> None:
    scene = home.with_object(arm_box).allow("box", "link2")
    stage = ModifyScene("attach", attach=("bx", "flange"))
    assert not _forward(scene, stage).plan()
    assert stage.failures[0].comment.startswith("attach 'bx': unknown object 'bx'")
    assert "box" in stage.failures[0].comment
    stage = ModifyScene("allow", allow_collisions=("box", "grippr"))
    assert not _forward(scene, stage).plan()
    comment = stage.failures[0].comment
    assert "unknown link, object, end effector or group 'grippr'" in comment
    assert "gripper" in comment


def test_callback_runs_last(home: PlanningScene, arm_box: CollisionObject) -> None:
    seen: list[list[str]] = []

    def callback(scene: PlanningScene, properties: dict[str, object]) -> PlanningScene:
        seen.append(sorted(scene.objects))
        return scene.allow("box", "link2")

    task = _forward(home, ModifyScene("add", add=[arm_box], callback=callback))
    assert seen == [["box"]] and task.num_solutions == 1


def test_attaching_an_object_resting_on_the_table(
    pick_scene: PlanningScene, panda: RobotModel
) -> None:
    # The pick demo attaches the object before allowing object–table contact: touching
    # (float-precision penetration) is no collision, a real penetration is.
    grasp = pick_scene.allow("object", list(panda.end_effectors["hand"].links))
    attach = ModifyScene("attach object", attach=("object", "panda_link8"))
    task = _forward(grasp, attach)
    assert task.num_solutions == 1 and "object" in _end(task).attached
    sunk = grasp.move_object("object", at(0.5, -0.25, 0.115))
    stage = ModifyScene("attach object", attach=("object", "panda_link8"))
    assert not _forward(sunk, stage).plan()
    assert stage.failures[0].comment == "in collision: object – table"
