"""FixCollisionObjects: objects pushed out of the robot, deep penetrations refused."""

from __future__ import annotations

import numpy as np
import pytest

from taskc.core import Direction, Task
from taskc.errors import InitError
from taskc.robot import RobotModel
from taskc.scene import Box, CollisionObject, PlanningScene
from taskc.stages.current_state import CurrentState
from taskc.stages.fix_collision_objects import FixCollisionObjects
from taskc.stages.fixed_state import FixedState

from .conftest import at


def _scene(testbot: RobotModel, x: float) -> PlanningScene:
    """A 10 cm cube beside link2 (half width 0.03 m): penetration 0.08 - x."""
    box = CollisionObject("box", Box((0.1, 0.1, 0.1)), at(x, 0.0, 0.45))
    return PlanningScene(testbot, testbot.state(["home", "open"]), [box])


def _fixed(scene: PlanningScene, stage: FixCollisionObjects) -> Task:
    task = Task("t", [CurrentState("current state", scene, ignore_collisions=True), stage])
    task.plan()
    return task


def test_shallow_penetration_is_fixed(testbot: RobotModel) -> None:
    scene = _scene(testbot, 0.06)
    assert scene.colliding_pairs()
    stage = FixCollisionObjects("fix", max_penetration=0.04)
    task = _fixed(scene, stage)
    assert task.num_solutions == 1
    end = task.solutions[0].end
    assert end is not None and end.scene.is_valid()
    moved = end.scene.objects["box"].pose.translation
    assert moved[0] >= 0.08 and moved[1:] == pytest.approx([0.0, 0.45], abs=1e-6)
    arrows = [m for m in stage.solutions[0].markers if m.kind == "arrow"]
    assert arrows and not any(m.data["failed"] for m in arrows)


def test_given_direction_is_used(testbot: RobotModel) -> None:
    stage = FixCollisionObjects("fix", max_penetration=0.04, direction=(0.0, 2.0, 0.0))
    task = _fixed(_scene(testbot, 0.06), stage)
    assert task.num_solutions == 1
    end = task.solutions[0].end
    assert end is not None and end.scene.is_valid()
    moved = end.scene.objects["box"].pose.translation
    assert moved[0] == pytest.approx(0.06) and moved[1] > 0.0 and moved[2] == pytest.approx(0.45)


def test_deep_penetration_fails(testbot: RobotModel) -> None:
    stage = FixCollisionObjects("fix", max_penetration=0.01)
    task = _fixed(_scene(testbot, 0.04), stage)
    assert not task.plan()
    comment = stage.failures[0].comment
    assert comment.startswith("penetration of ") and "box – link2" in comment
    assert comment.endswith("exceeds max_penetration 0.01")
    assert stage.failures[0].markers[-1].data["failed"] is True


def test_collision_free_scene_passes_unchanged(testbot: RobotModel) -> None:
    scene = _scene(testbot, 0.5)
    task = _fixed(scene, FixCollisionObjects("fix", max_penetration=0.04))
    assert task.solutions[0].end.scene is scene  # type: ignore[union-attr]


def test_backward(testbot: RobotModel) -> None:
    stage = FixCollisionObjects("fix", max_penetration=0.04, propagate=Direction.BACKWARD)
    task = Task("t", [stage, FixedState("s", _scene(testbot, 0.06), ignore_collisions=True)])
    assert task.plan()
    assert task.solutions[0].start.scene.is_valid()  # type: ignore[union-attr]
    assert np.isfinite(task.solutions[0].cost)


def test_max_penetration_is_required(testbot: RobotModel) -> None:
    task = Task("t", [CurrentState("c", _scene(testbot, 0.5)), FixCollisionObjects("fix")])
    with pytest.raises(InitError, match=r"property 'max_penetration'.* is undefined"):
        task.init()
