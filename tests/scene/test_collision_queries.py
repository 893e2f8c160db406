"""Collision verdicts, colliding pairs, contacts and distances on the Panda."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from scene_setup import at

from taskc.scene import CollisionObject, Mesh, PlanningScene, SceneError, Sphere

FINGERS = ["panda_leftfinger", "panda_rightfinger"]


@pytest.fixture(scope="module")
def folded(panda, ready):
    """The arm folded back into its own base."""
    q = ready.copy()
    q[1], q[3], q[5] = 1.76, -3.0, 2.0
    return q


def test_ready_is_collision_free_thanks_to_the_srdf(panda, ready, boxes_scene):
    bare = PlanningScene(panda, ready)
    assert bare.is_valid() and bare.colliding_pairs() == []
    assert boxes_scene.is_valid() and boxes_scene.colliding_pairs() == []
    # the hand touches its fingers: only the SRDF's disabled pair keeps `ready` valid
    assert frozenset(("panda_hand", "panda_leftfinger")) in panda.disabled_collisions
    forced = bare.forbid("panda_hand", "panda_leftfinger")
    assert not forced.is_valid()
    assert forced.colliding_pairs() == [("panda_hand", "panda_leftfinger")]


def test_links_forced_into_contact_are_reported_by_name(panda, folded):
    scene = PlanningScene(panda, folded)
    assert not scene.is_valid()
    pairs = scene.colliding_pairs()
    assert ("panda_link1", "panda_link5") in pairs and ("panda_link0", "panda_link6") in pairs
    assert all(a < b and a.startswith("panda_") for a, b in pairs)
    assert pairs == sorted(set(pairs))
    allowed = scene
    for a, b in pairs:
        allowed = allowed.allow(a, b)
    assert allowed.is_valid()


def test_colliding_pairs_name_objects_and_links(boxes_scene, ready):
    hand = boxes_scene.frame_pose("panda_hand")
    scene = boxes_scene.move_object("obstacle", hand)
    pairs = scene.colliding_pairs()
    assert ("obstacle", "panda_hand") in pairs
    assert all("obstacle" in pair for pair in pairs)
    contacts = scene.contacts()
    assert {c.pair for c in contacts} == set(pairs)
    assert all(c.depth >= 0 and np.isclose(np.linalg.norm(c.normal), 1) for c in contacts)


def test_touch_links_and_acm_apply_to_attached_objects(boxes_scene):
    ball = CollisionObject("ball", Sphere(0.03), boxes_scene.frame_pose("tcp"))
    scene = boxes_scene.with_object(ball)
    assert scene.colliding_pairs() == [("ball", "panda_leftfinger"), ("ball", "panda_rightfinger")]
    held = scene.attach("ball", "panda_hand", FINGERS)
    assert held.is_valid()
    assert not scene.attach("ball", "panda_hand").is_valid()  # fingers not touch links
    # a held object still hits the world: lower the table onto it
    tcp = held.frame_pose("tcp").translation
    table = held.move_object("table", at(tcp[0], tcp[1], tcp[2] - 0.03))
    assert ("ball", "table") in table.colliding_pairs()
    assert ("ball", "table") not in table.allow("ball", "table").colliding_pairs()


def test_min_distance_is_positive_when_free_and_names_the_pair(boxes_scene):
    clearance = boxes_scene.min_distance()
    assert clearance.distance > 0 and clearance.pair is not None
    assert clearance.pair == tuple(sorted(clearance.pair))
    a, b = clearance.points
    assert np.isclose(np.linalg.norm(a - b), clearance.distance, atol=1e-6)


def test_min_distance_sphere_above_box_is_analytic(boxes_scene):
    radius, gap = 0.04, 0.07
    below_tcp = boxes_scene.frame_pose("tcp") * at(0, 0, 0.1)  # tcp z points down
    centre = below_tcp.translation
    ball = CollisionObject("ball", Sphere(radius), below_tcp)
    held = boxes_scene.with_object(ball).attach("ball", "panda_hand")
    top = centre[2] - radius - gap
    block = at(centre[0] + 0.02, centre[1] - 0.01, top - 0.25)  # obstacle is 0.5 m tall
    scene = held.move_object("obstacle", block).without_object("wall").without_object("shelf")
    scene = scene.allow_all("table")
    clearance = scene.min_distance(include="world")
    assert clearance.pair == ("ball", "obstacle")
    assert clearance.distance == pytest.approx(gap, abs=1e-6)
    ball_point, box_point = clearance.points
    assert np.allclose(ball_point, centre - [0, 0, radius], atol=1e-6)
    assert box_point[2] == pytest.approx(top, abs=1e-6)
    # the self-only query ignores the world; a collision gives a distance <= 0
    assert scene.min_distance(include="self").pair != ("ball", "obstacle")
    lowered = scene.move_object("obstacle", block * at(0, 0, gap + 0.01))
    assert lowered.min_distance(include="world").distance <= 0


def test_min_distance_with_nothing_to_check(panda, ready):
    empty = PlanningScene(panda, ready).allow_all(panda.links)
    clearance = empty.min_distance()
    assert clearance.distance == float("inf") and clearance.pair is None
    assert empty.is_valid()


def test_mesh_objects_collide(panda, boxes_scene):
    hand_stl = str(panda.urdf_path.parent.parent / "meshes" / "collision" / "hand.stl")
    mesh = CollisionObject("hand_copy", Mesh(hand_stl), boxes_scene.frame_pose("panda_hand"))
    scene = boxes_scene.with_object(mesh)
    assert ("hand_copy", "panda_hand") in scene.colliding_pairs()
    assert scene.move_object("hand_copy", at(2, 2, 2)).is_valid()


def test_is_valid_takes_lists_and_arrays(boxes_scene, ready):
    assert boxes_scene.is_valid(list(ready)) and boxes_scene.is_valid(ready)


@pytest.mark.parametrize("include", ["all", "world", "self"])
def test_min_distance_bound_search_equals_brute_force(panda, boxes_scene, include):
    world = boxes_scene.world
    rng = np.random.default_rng(5)
    for _ in range(40):
        q = panda.random_state(rng)
        got = boxes_scene.min_distance(q, include)
        binding = boxes_scene._bind()
        model, geometry = world.model, world.geometry
        pin.updateGeometryPlacements(model, world.data, geometry, world.geometry_data, q)
        distances = []
        for k in binding.active_indices:
            i, j = world.pairs[k]
            touches_world = any(world.owners[g] in boxes_scene.objects for g in (i, j))
            if (include == "world" and not touches_world) or (include == "self" and touches_world):
                continue
            d = pin.computeDistance(world.geometry, world.geometry_data, k).min_distance
            distances.append(d)
        assert got.distance == pytest.approx(min(distances), abs=1e-9)


def test_batch_checks_agree_with_single_checks(panda, boxes_scene):
    rng = np.random.default_rng(9)
    states = np.array([panda.random_state(rng) for _ in range(300)])
    ball = CollisionObject("ball", Sphere(0.04), boxes_scene.frame_pose("tcp"))
    held = boxes_scene.with_object(ball).attach("ball", "panda_hand", FINGERS)
    moved = held.move_object("obstacle", at(0.3, 0.3, 0.3)).allow("panda_hand", "table")
    for _ in range(2):  # alternate scenes of one world: each batch re-syncs the pool
        for scene in (boxes_scene, held, moved):
            single = np.array([scene.is_valid(q) for q in states])
            assert 0 < single.sum() < len(states)
            for threads in (1, 2):
                assert np.array_equal(scene.are_valid(states, threads), single)
            assert scene.all_valid(states[single])
            assert not scene.all_valid(states)
    assert boxes_scene.are_valid(states[:0]).shape == (0,)
    with pytest.raises(SceneError, match=r"states need shape \(N, 8\), got \(8,\)"):
        boxes_scene.are_valid(states[0])
