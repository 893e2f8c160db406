"""MTC's Connect compatibility and scene equality."""

from __future__ import annotations

import numpy as np
from scene_setup import at

from taskc.scene import CollisionObject, PlanningScene, Sphere


def test_connect_compatibility_follows_mtc(boxes_scene, panda):
    scene = boxes_scene.with_object(CollisionObject("object", Sphere(0.02), at(0.3, 0.2, 0.1)))
    assert scene.is_compatible(scene)
    moved = scene.move_object("object", at(0.4, 0.2, 0.1))
    assert not scene.is_compatible(moved)
    assert scene.is_compatible(moved.move_object("object", at(0.3, 0.2, 0.1)))
    assert scene.is_compatible(scene.move_object("object", at(0.3 + 5e-5, 0.2, 0.1)))
    held = scene.attach("object", "panda_hand")
    assert not scene.is_compatible(held) and not held.is_compatible(scene)
    assert held.is_compatible(scene.attach("object", "panda_hand"))
    other_pose = moved.attach("object", "panda_hand")
    assert not held.is_compatible(other_pose)
    assert not held.is_compatible(scene.attach("object", "panda_link7"))
    # joint states and the ACM do not matter; a different shape does
    q = panda.random_state(np.random.default_rng(1))
    assert held.is_compatible(held.with_state(q).allow("object", "table"))
    assert not scene.is_compatible(
        scene.with_object(CollisionObject("object", Sphere(0.03), at(0.3, 0.2, 0.1)))
    )
    assert not scene.is_compatible(boxes_scene)


def test_equality_is_exact(boxes_scene, ready):
    assert boxes_scene == boxes_scene.with_state(ready.copy())
    assert boxes_scene != boxes_scene.with_state(ready + 1e-9)
    assert boxes_scene != boxes_scene.allow("panda_hand", "table")
    assert boxes_scene == boxes_scene.allow("panda_hand", "table").forbid(
        "panda_hand", "table"
    ).with_acm(boxes_scene.acm)
    assert boxes_scene != boxes_scene.move_object("table", at(0, 0, -0.031))
    assert boxes_scene == PlanningScene(boxes_scene.robot, ready, boxes_scene.objects.values())


def test_acm_starts_from_the_srdf(boxes_scene, panda):
    for pair in panda.disabled_collisions:
        assert boxes_scene.acm.allowed(*pair)
    assert not boxes_scene.acm.allowed("panda_hand", "table")
