"""The scene works the same on every bundled robot."""

from __future__ import annotations

import numpy as np
import pytest

from taskc.robot import load_robot
from taskc.scene import CollisionObject, PlanningScene, Sphere


@pytest.mark.parametrize(
    ("name", "state"), [("testbot", "home"), ("ur5", "home"), ("baxter", "neutral")]
)
def test_named_state_is_free_and_objects_follow_their_links(name, state):
    robot = load_robot(name)
    scene = PlanningScene(robot, robot.state(state))
    assert scene.is_valid() and scene.colliding_pairs() == []
    assert scene.min_distance().distance > 0
    for eef in robot.end_effectors.values():
        link = eef.parent_link
        ball = CollisionObject(f"ball_{eef.name}", Sphere(0.01), scene.frame_pose(link))
        touching = scene.with_object(ball)
        assert any(ball.name in pair for pair in touching.colliding_pairs())
        held = touching.attach(ball.name, link, eef.links)
        touch = {link, *eef.links}
        assert held.colliding_pairs() == [
            pair for pair in touching.colliding_pairs() if not touch.intersection(pair)
        ]
        q = robot.random_state(np.random.default_rng(0))
        assert held.frame_pose(ball.name, q).isApprox(robot.fk(q, link))
