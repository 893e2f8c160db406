"""The scene's collision verdicts agree with an independent python-fcl oracle."""

from __future__ import annotations

import numpy as np
import pytest
from scene_oracle import Oracle
from scene_setup import BOXES

from taskc.scene import CollisionObject, Cylinder

N_STATES = 2000
TOUCH = ("panda_leftfinger", "panda_rightfinger")


@pytest.fixture(scope="module")
def setup(panda, ready, boxes_scene):
    oracle = Oracle.for_robot(panda)
    for name, (shape, pose) in BOXES.items():
        oracle.add_world(name, shape, pose.homogeneous)
    # a tool held between the fingers: placed at the TCP at `ready`, then attached
    tool_shape = Cylinder(0.02, 0.15)
    tool_pose = boxes_scene.frame_pose("tcp")
    with_tool = boxes_scene.with_object(CollisionObject("tool", tool_shape, tool_pose))
    with_tool.is_valid()  # bound: the edits below update its pair decisions incrementally
    attached = with_tool.attach("tool", "panda_hand", TOUCH)
    attached.is_valid()
    held = attached.allow("tool", "obstacle")
    values = dict(zip(panda.joint_names, ready, strict=True))
    hand_ready = oracle.kinematics.link_poses(values)["panda_hand"]
    oracle.add_held(
        "tool", tool_shape, "panda_hand", np.linalg.inv(hand_ready) @ tool_pose.homogeneous
    )
    boxes_scene.is_valid()
    acm = (
        boxes_scene.allow("panda_hand", "table")
        .allow_all("wall")
        .forbid("panda_link5", "panda_link7")  # an SRDF-disabled pair, checked again
    )
    return oracle, {"plain": boxes_scene, "acm": acm, "held": held}


def expected(variant: str, pairs: set[tuple[str, str]], disabled) -> list[tuple[str, str]]:
    keep = []
    for a, b in pairs:
        robot_pair = frozenset((a, b))
        if variant != "held" and "tool" in (a, b):
            continue
        if variant == "held" and {a, b} in ({"tool", "obstacle"}, {"tool", "panda_hand"}):
            continue
        if variant == "held" and "tool" in (a, b) and ({a, b} - {"tool"}) <= set(TOUCH):
            continue
        if variant == "acm":
            if {a, b} == {"panda_hand", "table"} or "wall" in (a, b):
                continue
            if robot_pair == {"panda_link5", "panda_link7"}:
                keep.append((a, b))
                continue
        if robot_pair in disabled:
            continue
        keep.append((a, b))
    return sorted(keep)


def test_verdicts_and_pairs_match_fcl_oracle(panda, setup):
    oracle, scenes = setup
    rng = np.random.default_rng(7)
    mismatches = []
    counts = dict.fromkeys(scenes, 0)
    for _ in range(N_STATES):
        q = panda.random_state(rng)
        pairs = oracle.colliding(q)
        for variant, scene in scenes.items():
            want = expected(variant, pairs, panda.disabled_collisions)
            verdict = scene.is_valid(q)
            got = scene.colliding_pairs(q)
            counts[variant] += not verdict
            if verdict != (not want) or got != want:
                mismatches.append((variant, q.round(4).tolist(), want, got, verdict))
    assert mismatches == []
    # the sample covers both outcomes in every variant
    for variant, n in counts.items():
        assert 0.1 * N_STATES < n < 0.9 * N_STATES, (variant, n)


def test_min_distance_matches_fcl_oracle(panda, setup, boxes_scene):
    oracle, _ = setup
    rng = np.random.default_rng(11)
    checked = 0
    while checked < 40:
        q = panda.random_state(rng)
        if not boxes_scene.is_valid(q):
            continue
        checked += 1
        want, want_pair = oracle.min_distance(q, panda.disabled_collisions)
        got = boxes_scene.min_distance(q)
        assert got.distance == pytest.approx(want, abs=1e-5), q.tolist()
        assert got.pair == want_pair or abs(got.distance - want) < 1e-5
