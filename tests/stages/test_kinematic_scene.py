"""PlanningScene as core's KinematicScene: the robot cost terms on real scenes."""

from __future__ import annotations

import numpy as np
import pytest

from taskc.core import Clearance, KinematicScene, LinkMotion, SubTrajectory
from taskc.core.state import InterfaceState
from taskc.robot import RobotModel
from taskc.robot.trajectory import JointTrajectory
from taskc.scene import Box, CollisionObject, PlanningScene

from .conftest import at


@pytest.fixture()
def scene(testbot: RobotModel) -> PlanningScene:
    box = CollisionObject("box", Box((0.1, 0.1, 0.1)), at(0.5, 0.0, 0.45))
    return PlanningScene(testbot, testbot.state(["home", "open"]), [box])


def test_scene_satisfies_the_protocol(scene: PlanningScene) -> None:
    assert isinstance(scene, KinematicScene)


def test_joint_positions_and_link_pose(scene: PlanningScene, testbot: RobotModel) -> None:
    assert list(scene.joint_positions(["joint2", "finger_joint"])) == [0.0, 0.04]
    pose = scene.link_pose("flange", ["joint2"], np.array([0.5]))
    expected = testbot.fk(testbot.state({"joint2": 0.5}, base=scene.q), "flange")
    assert np.allclose(pose, expected.homogeneous)
    assert np.allclose(scene.link_pose("box", [], np.zeros(0)), at(0.5, 0.0, 0.45).homogeneous)
    with pytest.raises(KeyError):
        scene.link_pose("nowhere", [], np.zeros(0))


def test_clearance_to_the_world(scene: PlanningScene) -> None:
    result = scene.clearance([], np.zeros(0), group=None, with_world=True, cumulative=False)
    reference = scene.min_distance(include="world")
    assert result.distance == pytest.approx(reference.distance, abs=1e-6)
    assert (result.link_a, result.link_b) == reference.pair
    total = scene.clearance([], np.zeros(0), group=None, with_world=True, cumulative=True)
    assert total.distance > result.distance
    gripper = scene.clearance([], np.zeros(0), group="gripper", with_world=True, cumulative=False)
    assert gripper.distance >= result.distance
    assert {gripper.link_a, gripper.link_b} & {"left_finger", "right_finger"}


def test_clearance_self(scene: PlanningScene) -> None:
    result = scene.clearance([], np.zeros(0), group=None, with_world=False, cumulative=False)
    assert result.distance == pytest.approx(scene.min_distance(include="self").distance, abs=1e-6)


def test_cost_terms_on_a_scene(scene: PlanningScene, testbot: RobotModel) -> None:
    names = list(testbot.joint_names)
    positions = np.array([testbot.state(["home", "open"]), testbot.state(["bent", "open"])])
    trajectory = JointTrajectory(tuple(names), positions)
    sub = SubTrajectory(trajectory)
    sub.start = InterfaceState(scene)
    sub.end = InterfaceState(scene.with_state(positions[-1]))
    cost, _ = LinkMotion("flange")(sub)
    start, end = testbot.fk(positions[0], "flange"), testbot.fk(positions[1], "flange")
    assert cost == pytest.approx(np.linalg.norm(end.translation - start.translation))
    cost, comment = Clearance()(sub)
    assert np.isfinite(cost) and comment.startswith("Clearance: average distance")
