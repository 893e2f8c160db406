"""Frame lookup in a scene: world, robot links and tool frames, objects, subframes."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import pinocchio as pin

from taskc.scene.objects import AttachedObject, CollisionObject
from taskc.scene.queries import FloatArray
from taskc.scene.robot_info import WORLD_FRAME, RobotInfo


def robot_frame_pose(info: RobotInfo, data: Any, frame_id: int, q: FloatArray) -> pin.SE3:
    """World pose of robot frame ``frame_id`` at ``q`` (computed in ``data``).

    Raises:
        ValueError: ``q`` has the wrong size (from pinocchio).
    """
    model = info.robot.model
    pin.forwardKinematics(model, data, q)
    return pin.SE3(pin.updateFramePlacement(model, data, frame_id))


def _object(
    base: str, objects: Mapping[str, CollisionObject], attached: Mapping[str, AttachedObject]
) -> CollisionObject | None:
    if base in objects:
        return objects[base]
    held = attached.get(base)
    return held.object if held is not None else None


def world_pose(
    info: RobotInfo,
    data: Any,
    objects: Mapping[str, CollisionObject],
    attached: Mapping[str, AttachedObject],
    name: str,
    q: FloatArray,
) -> pin.SE3 | None:
    """World pose of frame ``name`` at ``q``, or None for an unknown name.

    Names: ``"world"``, robot links and tool frames, world and attached
    objects, and ``"object/subframe"``.
    """
    if name == WORLD_FRAME:
        return pin.SE3.Identity()
    frame_id = info.frame_ids.get(name)
    if frame_id is not None:
        return robot_frame_pose(info, data, frame_id, q)
    base, _, sub = name.partition("/")
    obj = _object(base, objects, attached)
    if obj is None or (sub and sub not in obj.subframes):
        return None
    pose = obj.pose
    if base in attached:
        link_id = info.frame_ids[attached[base].link]
        pose = robot_frame_pose(info, data, link_id, q) * pose
    return pose * obj.subframes[sub] if sub else pin.SE3(pose)


def has_frame(
    info: RobotInfo,
    objects: Mapping[str, CollisionObject],
    attached: Mapping[str, AttachedObject],
    name: str,
) -> bool:
    """Whether :func:`world_pose` knows ``name``."""
    if name == WORLD_FRAME or name in info.frame_ids:
        return True
    base, _, sub = name.partition("/")
    obj = _object(base, objects, attached)
    return obj is not None and (not sub or sub in obj.subframes)


def frame_names(
    info: RobotInfo,
    objects: Mapping[str, CollisionObject],
    attached: Mapping[str, AttachedObject],
) -> list[str]:
    """Every name :func:`world_pose` knows, sorted."""
    names = {WORLD_FRAME, *info.frame_ids}
    for obj in [*objects.values(), *(held.object for held in attached.values())]:
        names.add(obj.name)
        names.update(f"{obj.name}/{sub}" for sub in obj.subframes)
    return sorted(names)
