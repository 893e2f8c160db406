"""Fixtures of the generator, IK and scene stage tests: robots and pick-and-place scenes."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pinocchio as pin
import pytest

from taskc.robot import RobotModel, load_robot
from taskc.scene import Box, CollisionObject, Cylinder, PlanningScene
from taskc.stages.frames import IKFrame
from taskc.testing import reset_mockup_ids


@pytest.fixture(autouse=True)
def _fresh_mockup_ids() -> Iterator[None]:
    reset_mockup_ids()
    yield


@pytest.fixture(scope="session")
def panda() -> RobotModel:
    """The Panda with its hand."""
    return load_robot("panda")


@pytest.fixture(scope="session")
def testbot() -> RobotModel:
    """The 3-joint test arm with its gripper."""
    return load_robot("testbot")


def at(x: float, y: float, z: float) -> pin.SE3:
    """A world pose without rotation."""
    return pin.SE3(np.eye(3), np.array([x, y, z]))


@pytest.fixture(scope="session")
def table() -> CollisionObject:
    """MTC's pick_place demo table: top surface at z = 0."""
    return CollisionObject("table", Box((0.4, 0.5, 0.1)), at(0.5, -0.25, -0.05))


@pytest.fixture(scope="session")
def bottle() -> CollisionObject:
    """MTC's pick_place demo object: a cylinder standing on the table."""
    return CollisionObject("object", Cylinder(0.02, 0.25), at(0.5, -0.25, 0.125))


@pytest.fixture()
def pick_scene(panda: RobotModel, table: CollisionObject, bottle: CollisionObject) -> PlanningScene:
    """The Panda at ``ready`` with the demo's table and object."""
    return PlanningScene(panda, panda.state(["ready", "open"]), [table, bottle])


@pytest.fixture(scope="session")
def grasp_frame() -> IKFrame:
    """The demo's grasp frame on panda_link8: 0.1 m out, the hand's z horizontal.

    MTC builds ``[0, 0, 0.1, 1.571, 0.785, 1.571]`` as Rx·Ry·Rz (not URDF rpy).
    """
    rotation = pin.utils.rotate("x", 1.571) @ pin.utils.rotate("y", 0.785)
    rotation = rotation @ pin.utils.rotate("z", 1.571)
    return IKFrame("panda_link8", pin.SE3(rotation, np.array([0.0, 0.0, 0.1])))
