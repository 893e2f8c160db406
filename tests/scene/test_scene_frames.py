"""Frame poses: links, tool frames, objects, subframes, attached objects."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from scene_setup import at

from taskc.scene import CollisionObject, Cylinder


def tool(scene):
    subframes = {
        "tip": at(0.0, 0.0, 0.075),
        "side": pin.SE3(pin.utils.rotate("x", 0.5), np.array([0.02, 0, 0])),
    }
    return CollisionObject("tool", Cylinder(0.02, 0.15), scene.frame_pose("tcp"), subframes)


def test_robot_frames_match_robot_fk(boxes_scene, panda, ready):
    for frame in ("panda_link8", "panda_hand", "tcp", "panda_hand_tcp"):
        assert boxes_scene.frame_pose(frame).isApprox(panda.fk(ready, frame))
    q = panda.random_state(np.random.default_rng(3))
    assert boxes_scene.frame_pose("tcp", q).isApprox(panda.fk(q, "tcp"))
    assert boxes_scene.frame_pose("world").isIdentity()


def test_subframe_pose_in_world_and_in_other_frames(boxes_scene):
    scene = boxes_scene.with_object(tool(boxes_scene))
    obj = scene.objects["tool"]
    tip = scene.frame_pose("tool/tip")
    assert tip.isApprox(obj.pose * obj.subframes["tip"])
    assert np.allclose(tip.translation - obj.pose.translation, obj.pose.rotation[:, 2] * 0.075)
    table = scene.frame_pose("table")
    assert scene.frame_pose("tool/side", relative_to="table").isApprox(
        table.inverse() * obj.pose * obj.subframes["side"]
    )
    assert scene.frame_pose("tool/tip", relative_to="tool").isApprox(obj.subframes["tip"])


def test_attached_object_moves_with_its_link(boxes_scene, panda):
    world_pose = boxes_scene.frame_pose("tcp")
    held = boxes_scene.with_object(tool(boxes_scene)).attach("tool", "panda_hand")
    assert held.frame_pose("tool").isApprox(world_pose)  # attaching keeps the world pose
    relative = held.attached["tool"].object.pose
    assert relative.isApprox(panda.fk(held.q, "panda_hand").inverse() * world_pose)
    q = panda.random_state(np.random.default_rng(4))
    moved = held.with_state(q)
    assert moved.frame_pose("tool").isApprox(panda.fk(q, "panda_hand") * relative)
    assert moved.frame_pose("tool/tip", relative_to="tcp").isApprox(
        held.frame_pose("tool/tip", relative_to="tcp")
    )
    # detaching leaves it where the link put it
    dropped = moved.detach("tool")
    assert "tool" in dropped.objects and "tool" not in dropped.attached
    assert dropped.frame_pose("tool").isApprox(moved.frame_pose("tool"))
    assert dropped.with_state(held.q).frame_pose("tool").isApprox(moved.frame_pose("tool"))


def test_frame_names_and_has_frame(boxes_scene):
    scene = boxes_scene.with_object(tool(boxes_scene)).attach("tool", "panda_hand")
    names = scene.frame_names()
    for name in ("world", "tcp", "panda_link0", "table", "tool", "tool/tip", "tool/side"):
        assert name in names and scene.has_frame(name)
    assert names == sorted(names)
    assert not scene.has_frame("tool/nope") and not scene.has_frame("nope")


def test_with_object_relative_to_a_link(boxes_scene):
    ball = CollisionObject("ball", Cylinder(0.01, 0.02), at(0, 0, 0.1))
    scene = boxes_scene.with_object(ball, relative_to="panda_link8")
    assert scene.frame_pose("ball", relative_to="panda_link8").isApprox(at(0, 0, 0.1))
