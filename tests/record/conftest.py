"""Fixtures of the recording tests: the Panda, a planned test task, and its recording."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import pytest

from taskc.core import Task
from taskc.robot import RobotModel, load_robot
from taskc.scene import PlanningScene

from .record_task import build_task

# No test starts a viewer; analytics stay off for anything rerun might spawn.
os.environ.setdefault("RERUN_ANALYTICS", "0")


@dataclass(frozen=True)
class Recorded:
    """A planned task and the recording written from it."""

    task: Task
    scene: PlanningScene
    path: Path
    info: object


@pytest.fixture(scope="session")
def panda() -> RobotModel:
    return load_robot("panda")


@pytest.fixture(scope="module")
def recorded(panda: RobotModel, tmp_path_factory: pytest.TempPathFactory) -> Recorded:
    from taskc.record.rerun_recorder import record_plan

    task, scene = build_task(panda)
    assert task.plan()
    path = tmp_path_factory.mktemp("rec") / "plan.rrd"
    info = record_plan(path, robot=panda, start_scene=scene, task=task, max_solutions_to_play=3)
    return Recorded(task, scene, path, info)
