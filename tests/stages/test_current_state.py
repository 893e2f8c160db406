"""CurrentState and FixedState: one spawn, cost 0, collision failures naming the pairs."""

from __future__ import annotations

import re

import pytest

from taskc.core import Task
from taskc.errors import InitError
from taskc.robot import RobotModel
from taskc.scene import Box, CollisionObject, PlanningScene
from taskc.stages.current_state import CurrentState
from taskc.stages.fixed_state import FixedState

from .conftest import at


def test_current_state_spawns_the_start_scene_once(pick_scene: PlanningScene) -> None:
    stage = CurrentState("current state", pick_scene)
    task = Task("t", [stage])
    assert task.plan()
    assert task.num_solutions == 1
    assert stage.num_computes == 1 and not stage.can_compute()
    solution = task.solutions[0]
    assert solution.cost == 0.0
    assert solution.end is not None and solution.end.scene is pick_scene


def test_current_state_default_properties() -> None:
    stage = CurrentState()
    assert stage.name == "current state"
    assert stage.properties.get("timeout") == 3.0
    assert stage.properties.get("ignore_collisions") is False
    assert stage.properties.get("marker_ns") == "current state"


def test_start_state_in_collision_names_the_pair(panda: RobotModel) -> None:
    hand = panda.fk(panda.state("ready"), "panda_hand").translation
    box = CollisionObject("box", Box((0.05, 0.05, 0.05)), at(*hand))
    scene = PlanningScene(panda, panda.state("ready"), [box])
    stage = CurrentState("current state", scene)
    task = Task("t", [stage])
    assert not task.plan()
    [failure] = stage.failures
    assert failure.comment.startswith("start state in collision: ")
    assert "box – panda_hand" in failure.comment
    assert {tuple(m.data["pair"]) for m in failure.markers if m.kind == "collision"} >= {
        ("box", "panda_hand")
    }


def test_ignore_collisions_spawns_a_colliding_start(panda: RobotModel) -> None:
    hand = panda.fk(panda.state("ready"), "panda_hand").translation
    box = CollisionObject("box", Box((0.05, 0.05, 0.05)), at(*hand))
    scene = PlanningScene(panda, panda.state("ready"), [box])
    task = Task("t", [CurrentState("current state", scene, ignore_collisions=True)])
    assert task.plan() and task.num_solutions == 1


def test_current_state_without_scene_is_an_init_error() -> None:
    task = Task("t", [CurrentState()])
    with pytest.raises(InitError, match="no start scene"):
        task.init()


def test_fixed_state_alone_gives_one_solution(testbot: RobotModel) -> None:
    # MTC SolutionMsg.DuplicateScenes: a task with only a FixedState has 1 solution.
    scene = PlanningScene(testbot, testbot.state("home"))
    task = Task("t", [FixedState("initial state", scene)])
    assert task.plan()
    assert task.num_solutions == 1 and task.solutions[0].cost == 0.0


def test_fixed_state_applies_its_state(testbot: RobotModel) -> None:
    scene = PlanningScene(testbot, testbot.state("home"))
    stage = FixedState("bent", scene, state=["bent", "open"])
    task = Task("t", [stage])
    assert task.plan()
    end = task.solutions[0].end
    assert end is not None
    assert list(end.scene.q) == list(testbot.state(["bent", "open"]))


def test_fixed_state_in_collision_fails(testbot: RobotModel) -> None:
    box = CollisionObject("box", Box((0.1, 0.1, 0.1)), at(0.0, 0.0, 0.45))
    stage = FixedState("initial state", PlanningScene(testbot, testbot.state("home"), [box]))
    task = Task("t", [stage])
    assert not task.plan()
    [failure] = stage.failures
    assert re.fullmatch(r"in collision: box – link\d(, box – link\d)*", failure.comment)


def test_fixed_state_unknown_named_state_is_an_init_error(testbot: RobotModel) -> None:
    scene = PlanningScene(testbot, testbot.state("home"))
    task = Task("t", [FixedState("initial state", scene, state="bnet")])
    with pytest.raises(InitError, match=r"invalid state: .*'bnet'.*bent"):
        task.init()
