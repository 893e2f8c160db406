"""PredicateFilter, PassThrough and NoOp: lifting, rejecting with comments, cost transforms."""

from __future__ import annotations

import pytest

from taskc.core import Direction, Solution, Task
from taskc.errors import InitError
from taskc.robot import RobotModel
from taskc.scene import Box, CollisionObject, PlanningScene
from taskc.stages.current_state import CurrentState
from taskc.stages.fixed_state import FixedState
from taskc.stages.noop import NoOp
from taskc.stages.pass_through import PassThrough
from taskc.stages.predicate_filter import PredicateFilter
from taskc.testing import GeneratorMockup

MODULE = "tests.stages.predicates_for_tests"


@pytest.fixture()
def cube_scene(testbot: RobotModel) -> PlanningScene:
    q = testbot.state(["home", "open"])
    cube = CollisionObject("cube", Box((0.02, 0.02, 0.02)), testbot.fk(q, "tcp"))
    return PlanningScene(testbot, q, [cube])


def test_applicability_test_of_the_pick_demo(cube_scene: PlanningScene) -> None:
    # pick_place demo: PredicateFilter "applicability test" around CurrentState.
    free = PredicateFilter(
        "applicability test",
        CurrentState("current state", cube_scene),
        predicate="object_not_attached",
        object="cube",
    )
    assert Task("t", [free]).plan()
    held = cube_scene.allow_all("cube").attach("cube", "flange")
    stage = PredicateFilter(
        "applicability test",
        CurrentState("current state", held),
        predicate="object_not_attached",
        object="cube",
    )
    task = Task("t", [stage])
    assert not task.plan()
    assert stage.failures[0].comment == (
        "object 'cube' is already attached to the robot and cannot be picked"
    )
    assert Task(
        "t",
        [PredicateFilter("f", CurrentState("c", held), predicate="object_attached", object="cube")],
    ).plan()


def test_object_is_inherited(cube_scene: PlanningScene) -> None:
    stage = PredicateFilter("f", CurrentState("c", cube_scene), predicate="object_attached")
    task = Task("t", [stage])
    task.set_property("object", "cube")
    assert not task.plan()
    assert stage.failures[0].comment == "object 'cube' is not attached to the robot"


def test_callable_by_module_path_rejects_with_its_comment() -> None:
    stage = PredicateFilter("f", GeneratorMockup([1.0, 3.0, 1.5]), predicate=f"{MODULE}:cheap")
    task = Task("t", [stage])
    task.plan()
    assert [s.cost for s in task.solutions] == [1.0, 1.5]
    assert [f.comment for f in stage.failures] == ["cost 3 is too high"]


def test_python_callable_and_ignore_filter() -> None:
    def reject(solution: Solution, properties: dict[str, object]) -> bool:
        return False

    stage = PredicateFilter("f", GeneratorMockup([1.0]), predicate=reject)
    task = Task("t", [stage])
    assert not task.plan()
    assert stage.failures[0].comment == "rejected by predicate 'reject'"
    ignoring = PredicateFilter("f", GeneratorMockup([1.0]), predicate=reject, ignore_filter=True)
    assert Task("t", [ignoring]).plan()


@pytest.mark.parametrize(
    ("predicate", "message"),
    [
        (None, "predicate is not specified"),
        (
            "object_not_atached",
            "unknown predicate 'object_not_atached' (did you mean 'object_not_attached'?)",
        ),
        ("no_such_module_xyz:f", "cannot import module 'no_such_module_xyz'"),
        (f"{MODULE}:nothing", f"module '{MODULE}' has no 'nothing'"),
        (f"{MODULE}:NOT_CALLABLE", "'NOT_CALLABLE' is not callable"),
    ],
)
def test_bad_predicates_are_init_errors(predicate: str | None, message: str) -> None:
    task = Task("t", [PredicateFilter("f", GeneratorMockup(), predicate=predicate)])
    with pytest.raises(InitError) as info:
        task.init()
    assert any(message in m for _, m in info.value.errors), info.value.errors


def test_pass_through_lifts_and_recosts() -> None:
    stage = PassThrough("p", GeneratorMockup([1.0, 2.0]))
    task = Task("t", [stage])
    task.plan()
    assert [s.cost for s in task.solutions] == [1.0, 2.0]
    doubled = PassThrough("p", GeneratorMockup([1.0, 2.0]), cost_term=lambda s: 2 * s.cost)
    task = Task("t", [doubled])
    task.plan()
    assert [s.cost for s in task.solutions] == [2.0, 4.0]


def test_noop_passes_the_scene_both_ways(cube_scene: PlanningScene) -> None:
    forward = Task("t", [CurrentState("c", cube_scene), NoOp("noop")])
    assert forward.plan()
    assert forward.solutions[0].end.scene is cube_scene  # type: ignore[union-attr]
    backward = Task("t", [NoOp("noop", Direction.BACKWARD), FixedState("f", cube_scene)])
    assert backward.plan()
    assert backward.solutions[0].start.scene is cube_scene  # type: ignore[union-attr]
    assert backward.solutions[0].cost == 0.0
