from __future__ import annotations

import pytest

from taskc.robot import RobotModel, load_robot


@pytest.fixture(scope="session")
def panda() -> RobotModel:
    return load_robot("panda")


@pytest.fixture(scope="session")
def testbot() -> RobotModel:
    return load_robot("testbot")
