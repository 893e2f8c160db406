"""Fixtures for the planning-scene tests: the Panda and a table with three boxes."""

from __future__ import annotations

import numpy as np
import pytest
from scene_setup import BOXES

from taskc.robot import load_robot
from taskc.scene import CollisionObject, PlanningScene


@pytest.fixture(scope="session")
def panda():
    return load_robot("panda")


@pytest.fixture(scope="session")
def ready(panda) -> np.ndarray:
    return panda.state("ready")


@pytest.fixture(scope="session")
def boxes_scene(panda, ready) -> PlanningScene:
    objects = [CollisionObject(name, shape, pose) for name, (shape, pose) in BOXES.items()]
    return PlanningScene(panda, ready, objects)
