"""ComputeIK's pre-check: does the end effector, placed at the target, collide?"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import coal
import numpy as np
import pinocchio as pin

from taskc.scene import PlanningScene
from taskc.scene.shapes import coal_geometry
from taskc.stages._gen_common import robot_of

__all__ = ["PlacedBody", "eef_collisions"]


@dataclass(frozen=True)
class PlacedBody:
    """A collision geometry at a world pose, owned by a link or an object."""

    owner: str
    geometry: Any
    pose: pin.SE3
    touch_links: frozenset[str] = frozenset()


def _transform(pose: pin.SE3) -> coal.Transform3s:
    return coal.Transform3s(np.asarray(pose.rotation), np.asarray(pose.translation))


def eef_collisions(
    scene: PlanningScene, link: str, link_target: pin.SE3
) -> list[tuple[tuple[str, str], np.ndarray]]:
    """Colliding pairs when ``link`` and everything it carries is placed at ``link_target``.

    As MTC's ``isTargetPoseColliding``: the links moved by the joint that moves
    ``link`` (its rigidly attached parent and all links below it, fingers at the
    scene's joint values) and the objects attached to them are rigidly moved so that
    ``link`` lands on ``link_target``. They are checked against the world objects
    and against the rest of the robot at its current state, except the links on the
    kinematic chain above them (which would move in a real solution); links fixed
    to the world (the base) are still checked. Allowed collisions (ACM, SRDF,
    touch links) are skipped.

    Args:
        scene: The scene (its robot state gives the finger positions).
        link: A robot link or tool frame.
        link_target: The world pose ``link`` is placed at.

    Returns:
        ``((a, b), contact point)`` per colliding pair, pairs sorted, sorted by pair.
    """
    robot = robot_of(scene)
    model = robot.model
    data = model.createData()
    pin.forwardKinematics(model, data, scene.q)
    pin.updateFramePlacements(model, data)
    fid = robot.frame_id(link)
    joint = int(model.frames[fid].parentJoint)
    moving_joints = {int(j) for j in model.subtrees[joint]} if joint else set()
    chain = {int(j) for j in model.supports[joint]} - {0}
    move = link_target * data.oMf[fid].inverse()
    acm = scene.acm

    moving: list[PlacedBody] = []
    static: list[PlacedBody] = []
    for go, owner in zip(robot.collision_model.geometryObjects, robot.geometry_links, strict=True):
        j = int(go.parentJoint)
        pose = data.oMi[j] * go.placement
        if j in moving_joints:
            moving.append(PlacedBody(owner, go.geometry, move * pose))
        elif j not in chain:
            static.append(PlacedBody(owner, go.geometry, pose))
    for name, held in scene.attached.items():
        j = int(model.frames[robot.frame_id(held.link)].parentJoint)
        pose = scene.frame_pose(name)
        body = PlacedBody(name, coal_geometry(held.object.shape), pose, held.touch_links)
        if j in moving_joints:
            moving.append(PlacedBody(name, body.geometry, move * pose, held.touch_links))
        elif j not in chain:
            static.append(body)
    for name, obj in scene.objects.items():
        static.append(PlacedBody(name, coal_geometry(obj.shape), obj.pose))

    found: dict[tuple[str, str], np.ndarray] = {}
    request = coal.CollisionRequest()
    for a in moving:
        ta = _transform(a.pose)
        for b in static:
            pair = (a.owner, b.owner) if a.owner <= b.owner else (b.owner, a.owner)
            if pair in found or a.owner == b.owner or acm.allowed(a.owner, b.owner):
                continue
            if b.owner in a.touch_links or a.owner in b.touch_links:
                continue
            result = coal.CollisionResult()
            if coal.collide(a.geometry, ta, b.geometry, _transform(b.pose), request, result):
                point = np.array(result.getContact(0).pos, dtype=float)
                found[pair] = point
    return sorted(found.items())
