"""Deriving scenes shares the robot and the collision world; errors name the fix."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scene_setup import BOXES, at

from taskc.scene import AttachedObject, CollisionObject, PlanningScene, SceneError, Sphere


def test_with_state_shares_world_and_binding(boxes_scene, panda, ready):
    boxes_scene.is_valid()
    q = panda.random_state(np.random.default_rng(0))
    moved = boxes_scene.with_state(q)
    assert moved.world is boxes_scene.world
    assert moved.robot is boxes_scene.robot
    assert moved._binding is boxes_scene._binding
    assert np.array_equal(moved.q, q) and np.array_equal(boxes_scene.q, ready)
    assert not moved.q.flags.writeable


def test_move_attach_detach_and_acm_edits_keep_the_world(boxes_scene):
    world = boxes_scene.world
    geometry = world.geometry
    derived = [
        boxes_scene.move_object("obstacle", at(0.4, 0.3, 0.25)),
        boxes_scene.attach("obstacle", "panda_hand"),
        boxes_scene.attach("obstacle", "panda_hand").detach("obstacle"),
        boxes_scene.allow("panda_hand", "table"),
        boxes_scene.forbid("panda_link0", "panda_link1"),
        boxes_scene.with_object(
            CollisionObject("wall", boxes_scene.objects["wall"].shape, at(2, 0, 0))
        ),
    ]
    for scene in derived:
        assert scene.world is world
        assert scene.world.geometry is geometry
        assert scene.robot.model is boxes_scene.robot.model


def test_new_geometry_gets_a_cached_world(boxes_scene):
    ball = CollisionObject("ball", Sphere(0.05), at(0.3, 0.3, 0.3))
    added = boxes_scene.with_object(ball)
    assert added.world is not boxes_scene.world
    assert added.world.geometry.ngeoms == boxes_scene.world.geometry.ngeoms + 1
    assert added.without_object("ball").world is boxes_scene.world
    assert boxes_scene.with_object(ball).world is added.world


def test_scenes_sharing_a_world_answer_for_themselves(boxes_scene, ready):
    hand = boxes_scene.frame_pose("panda_hand")
    hit = boxes_scene.move_object("obstacle", hand)
    allowed = hit.allow_all("obstacle")
    assert hit.world is boxes_scene.world is allowed.world
    for _ in range(3):
        assert boxes_scene.is_valid(ready)
        assert not hit.is_valid(ready)
        assert allowed.is_valid(ready)
        assert ("obstacle", "panda_hand") in hit.colliding_pairs()


def test_move_object_relative_to_a_frame(boxes_scene):
    pose = at(0.0, 0.0, 0.2)
    moved = boxes_scene.move_object("obstacle", pose, relative_to="panda_hand")
    expected = boxes_scene.frame_pose("panda_hand") * pose
    assert moved.frame_pose("obstacle").isApprox(expected)
    assert moved.frame_pose("obstacle", relative_to="panda_hand").isApprox(pose)


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (
            lambda s: s.move_object("obstacel", at(0, 0, 0)),
            "unknown object 'obstacel' (did you mean 'obstacle'?)",
        ),
        (lambda s: s.without_object("tabel"), "unknown object 'tabel' (did you mean 'table'?)"),
        (
            lambda s: s.attach("table", "panda_hnd"),
            "attach link: unknown link 'panda_hnd' (did you mean 'panda_hand'?)",
        ),
        (
            lambda s: s.attach("table", "panda_hand", ["panda_lefftinger"]),
            "touch link: unknown link 'panda_lefftinger' (did you mean 'panda_leftfinger'?)",
        ),
        (lambda s: s.detach("table"), "object 'table' is not attached to the robot"),
        (lambda s: s.detach("tool"), "unknown attached object 'tool' (none are defined)"),
        (
            lambda s: s.allow("panda_hand", "tabel"),
            "unknown link or object 'tabel' (did you mean 'table'?)",
        ),
        (
            lambda s: s.with_object(CollisionObject("panda_hand", Sphere(0.1))),
            "object name 'panda_hand' is taken by a robot frame",
        ),
        (lambda s: s.with_state(np.zeros(3)), "joint state needs 8 values, got shape (3,)"),
        (lambda s: s.is_valid(np.zeros(3)), "joint state needs 8 values, got shape (3,)"),
        (lambda s: s.frame_pose("tabel"), "unknown frame 'tabel' (did you mean 'table'?)"),
        (lambda s: s.frame_pose("table/top"), "unknown frame 'table/top'"),
    ],
)
def test_bad_edits_raise_clear_scene_errors(boxes_scene, edit, message):
    with pytest.raises(SceneError) as info:
        edit(boxes_scene)
    assert message in str(info.value)


def test_attached_objects_cannot_be_moved_or_removed(boxes_scene):
    held = boxes_scene.attach("obstacle", "panda_hand")
    for edit in (
        lambda: held.move_object("obstacle", at(0, 0, 0)),
        lambda: held.without_object("obstacle"),
        lambda: held.attach("obstacle", "panda_link7"),
    ):
        with pytest.raises(
            SceneError, match="'obstacle' is attached to the robot; detach it first"
        ):
            edit()


def test_constructor_rejects_duplicates(panda):
    ball = CollisionObject("ball", Sphere(0.1))
    with pytest.raises(SceneError, match="object 'ball' is already in the scene"):
        PlanningScene(panda, objects=[ball, ball])
    with pytest.raises(SceneError, match="object 'ball' is already in the scene"):
        PlanningScene(panda, objects=[ball], attached=[AttachedObject(ball, "panda_hand")])


def test_default_state_is_neutral_within_limits(panda):
    scene = PlanningScene(panda)
    assert np.all(scene.q >= panda.lower) and np.all(scene.q <= panda.upper)


def test_incremental_pair_decisions_equal_a_fresh_scene(boxes_scene, panda):
    ball = CollisionObject("ball", Sphere(0.03), at(0.3, 0.3, 0.3))
    scene = boxes_scene.with_object(ball)
    edits = [
        lambda s: s.attach("ball", "panda_hand", ["panda_leftfinger"]),
        lambda s: s.allow("ball", "table"),
        lambda s: s.allow_all("wall"),
        lambda s: s.forbid("panda_link5", "panda_link7"),
        lambda s: s.move_object("obstacle", at(0.1, 0.2, 0.3)),
        lambda s: s.forbid_all("wall"),
        lambda s: s.detach("ball"),
        lambda s: s.allow(["ball", "obstacle"], ["panda_hand", "panda_link7"]),
        lambda s: s.attach("obstacle", "panda_link7"),
    ]
    for edit in edits:
        scene.is_valid()  # bind, so that the edit derives its binding from this one
        scene = edit(scene)
        assert scene._binding is not None
        fresh = PlanningScene(
            panda, scene.q, scene.objects.values(), scene.attached.values(), scene.acm
        )
        assert fresh.world is scene.world
        assert np.array_equal(fresh._bind().active, scene._binding.active)
        assert fresh._bind().active_indices == scene._binding.active_indices
        for (j1, f1, p1), (j2, f2, p2) in zip(
            fresh._binding.placements, scene._binding.placements, strict=True
        ):
            assert (j1, f1) == (j2, f2) and p1.isApprox(p2)


LINKS = ("panda_link0", "panda_link3", "panda_link5", "panda_hand", "panda_leftfinger")
NAMES = (*LINKS, *BOXES)


@settings(
    max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(
    edits=st.lists(
        st.tuples(
            st.sampled_from(("allow", "forbid", "allow_all", "forbid_all", "attach")),
            st.sampled_from(NAMES),
            st.sampled_from(NAMES),
        ),
        max_size=6,
    )
)
def test_a_fresh_scene_decides_every_pair_as_from_scratch(boxes_scene, edits) -> None:
    scene = boxes_scene
    for edit, first, second in edits:
        if edit == "attach":
            if first in BOXES and first in scene.objects:
                scene = scene.attach(first, "panda_hand", touch_links=("panda_leftfinger",))
        elif edit in ("allow", "forbid"):
            if first != second:
                scene = getattr(scene, edit)(first, second)
        else:
            scene = getattr(scene, edit)(first)
    fresh = PlanningScene(
        scene.robot, scene.q, scene.objects.values(), scene.attached.values(), scene.acm
    )
    world = fresh.world
    # A fresh scene decides by way of the world's decisions for the robot's
    # default ACM, a derived one from its parent's: both as if from scratch.
    for one in (fresh, scene):
        assert np.array_equal(one._bind().decisions, world.decide(one.attached, one.acm))
