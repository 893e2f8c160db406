"""Batched checks on freshly built collision worlds (regression: uninitialized placements)."""

import numpy as np
import pinocchio as pin

from taskc.scene import Box, CollisionObject, Cylinder, PlanningScene


def test_are_valid_on_many_fresh_worlds_never_raises(panda):
    q = panda.state("ready")
    states = np.repeat(q[None], 5, axis=0)
    for i in range(60):
        objects = [
            CollisionObject(
                "table",
                Box((0.3, 0.3, 0.1 + 1e-4 * i)),
                pin.XYZQUATToSE3([0.3, 0, 0.3, 0, 0, 0, 1]),
            ),
            CollisionObject(
                "object", Cylinder(0.02, 0.1), pin.XYZQUATToSE3([0.3, 0, 0.45, 0, 0, 0, 1])
            ),
        ]
        scene = PlanningScene(panda, q, objects).attach(
            "object", "panda_hand", ["panda_leftfinger"]
        )
        flags = scene.are_valid(states)
        assert flags.tolist() == [scene.is_valid(s) for s in states]


def test_are_valid_of_no_states_is_empty(panda):
    scene = PlanningScene(panda, panda.state("ready"))
    assert scene.are_valid(np.zeros((0, panda.nq))).shape == (0,)
