"""Shapes and collision objects: validation, equality, MTC pose matching."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from scene_setup import at

from taskc.errors import TaskcError
from taskc.scene import (
    AttachedObject,
    Box,
    CollisionObject,
    Cylinder,
    Mesh,
    SceneError,
    Sphere,
)


def test_shapes_are_frozen_hashable_values():
    assert Box([0.1, 0.2, 0.3]) == Box((0.1, 0.2, 0.3))
    assert hash(Cylinder(0.1, 0.2)) == hash(Cylinder(0.1, 0.2))
    assert len({Sphere(0.1), Sphere(0.1), Sphere(0.2)}) == 2


@pytest.mark.parametrize(
    ("make", "text"),
    [
        (lambda: Box((0.1, -0.2, 0.3)), "box y must be a positive number"),
        (lambda: Box((0.1, 0.2)), "box size needs 3 values"),
        (lambda: Sphere(0.0), "sphere radius must be a positive number"),
        (lambda: Cylinder(0.1, float("nan")), "cylinder height"),
        (lambda: Mesh("no/such/mesh.stl"), "mesh file not found: 'no/such/mesh.stl'"),
    ],
)
def test_bad_shapes_raise_scene_errors(make, text):
    with pytest.raises(SceneError, match=text) as info:
        make()
    assert isinstance(info.value, TaskcError)


def test_object_copies_its_poses():
    pose = at(0.1, 0.2, 0.3)
    obj = CollisionObject("o", Sphere(0.1), pose, {"top": at(0, 0, 0.1)})
    pose.translation = np.zeros(3)
    assert np.allclose(obj.pose.translation, [0.1, 0.2, 0.3])
    with pytest.raises(TypeError):
        obj.subframes["other"] = pin.SE3.Identity()  # type: ignore[index]


@pytest.mark.parametrize("name", ["", "a/b"])
def test_object_names_are_checked(name):
    with pytest.raises(SceneError, match="object name must be a non-empty string"):
        CollisionObject(name, Sphere(0.1))


def test_object_equality_is_exact_and_matching_is_tolerant():
    a = CollisionObject("o", Box((0.1, 0.1, 0.1)), at(0.5, 0, 0))
    assert a == CollisionObject("o", Box((0.1, 0.1, 0.1)), at(0.5, 0, 0))
    nudged = a.with_pose(at(0.5 + 5e-5, 0, 0))
    assert nudged != a and nudged.matches(a)
    assert not a.with_pose(at(0.5 + 2e-4, 0, 0)).matches(a)
    assert not CollisionObject("o", Sphere(0.1), a.pose).matches(a)


def test_attached_object_always_touches_its_link():
    held = AttachedObject(CollisionObject("o", Sphere(0.01)), "panda_hand", frozenset({"x"}))
    assert held.touch_links == {"panda_hand", "x"}
    assert held.name == "o"
