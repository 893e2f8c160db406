"""The robot queries of core's ``KinematicScene`` protocol, answered by a PlanningScene."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from taskc.core.kinematic_scene import ClearanceResult
from taskc.scene.errors import SceneError
from taskc.scene.queries import FloatArray

if TYPE_CHECKING:
    from taskc.scene.scene import PlanningScene

__all__ = ["clearance", "joint_positions", "link_pose", "state_with"]


def _joint_index(scene: PlanningScene, name: str) -> int:
    index = getattr(scene.robot, "joint_index", None)
    if index is not None:
        return int(index(name))
    model = scene.robot.model
    joint = int(model.getJointId(name))
    if joint >= model.njoints:
        raise KeyError(name)
    return int(model.idx_qs[joint])


def joint_positions(scene: PlanningScene, joint_names: Sequence[str]) -> FloatArray:
    """The scene's values of ``joint_names``."""
    q = scene.q
    return np.array([q[_joint_index(scene, n)] for n in joint_names], dtype=float)


def state_with(
    scene: PlanningScene, joint_names: Sequence[str], positions: FloatArray
) -> FloatArray:
    """The scene's state vector with ``joint_names`` set to ``positions``."""
    q = np.array(scene.q, dtype=float)
    values = np.asarray(positions, dtype=float)
    if len(values) != len(joint_names):
        raise SceneError(f"{len(joint_names)} joint names but {len(values)} positions")
    for name, value in zip(joint_names, values, strict=True):
        q[_joint_index(scene, name)] = value
    return q


def link_pose(
    scene: PlanningScene, link: str, joint_names: Sequence[str], positions: FloatArray
) -> FloatArray:
    """World pose (4x4) of ``link`` (or any scene frame) with the given joints set.

    Raises:
        KeyError: ``link`` is no frame of the scene.
    """
    if not scene.has_frame(link):
        raise KeyError(link)
    q = state_with(scene, joint_names, positions)
    return np.asarray(scene.frame_pose(link, q).homogeneous)


def clearance(
    scene: PlanningScene,
    joint_names: Sequence[str],
    positions: FloatArray,
    *,
    group: str | None,
    with_world: bool,
    cumulative: bool,
) -> ClearanceResult:
    """Distance of ``group``'s links (all links if None) to world objects or to the robot.

    ``with_world`` selects pairs with a world object, else the robot's (and attached
    objects') pairs among themselves; with a group, only pairs with one of its links
    (or an object attached to one) count. The minimum over those pairs, or their
    sum with ``cumulative``; ``inf`` without pairs.
    """
    q = state_with(scene, joint_names, positions)
    world = scene.world
    binding = scene._bind()
    objects = frozenset(scene.objects)
    members: frozenset[str] | None = None
    if group is not None:
        groups = getattr(scene.robot, "groups", {})
        if group not in groups:
            raise SceneError(f"unknown group '{group}'")
        links = set(groups[group].links)
        held = {n for n, a in scene.attached.items() if a.link in links}
        members = frozenset(links | held)
    pin.updateGeometryPlacements(world.model, world.data, world.geometry, world.geometry_data, q)
    best = ClearanceResult(float("inf"))
    total = 0.0
    found = False
    for k in binding.active_indices:
        i, j = world.pairs[k]
        a, b = world.owners[i], world.owners[j]
        if (a in objects or b in objects) != with_world:
            continue
        if members is not None and a not in members and b not in members:
            continue
        result = pin.computeDistance(world.geometry, world.geometry_data, int(k))
        distance = float(result.min_distance)
        found = True
        total += distance
        if distance < best.distance:
            best = ClearanceResult(distance, *sorted((a, b)))
    if cumulative and found:
        return ClearanceResult(total, best.link_a, best.link_b)
    return best
