"""Fixtures of the solution-check tests: the Panda."""

from __future__ import annotations

import pytest

from taskc.robot import RobotModel, load_robot


@pytest.fixture(scope="session")
def panda() -> RobotModel:
    return load_robot("panda")
