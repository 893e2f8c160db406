"""Scene changes between two planning scenes, as the solution file's scene-change operations."""

from __future__ import annotations

from collections.abc import Iterable

import pinocchio as pin

from taskc.record.solution_model import PoseData, SceneChange
from taskc.scene import AllowedCollisionMatrix, CollisionObject, PlanningScene, same_pose
from taskc.scene.serialize import ANY, object_to_dict, pose_to_dict

__all__ = ["acm_changes", "object_changes", "pose_data", "scene_changes"]


def pose_data(pose: pin.SE3) -> PoseData:
    """A world pose as the file's ``{frame: world, xyz, quat}`` (``w >= 0``)."""
    return PoseData.model_validate(pose_to_dict(pose))


SAME_POSE_TOLERANCE = 1e-9
"""Poses closer than this (m, rad) are the same: float noise of a round trip is no move."""


def _same(a: CollisionObject, b: CollisionObject) -> bool:
    return a.shape == b.shape and same_pose(a.pose, b.pose, SAME_POSE_TOLERANCE)


def object_changes(before: PlanningScene, after: PlanningScene) -> list[SceneChange]:
    """Objects added, removed, moved, attached and detached from ``before`` to ``after``.

    The operations come in the order a replay needs them: detaches (an object
    let go, re-attached elsewhere or removed while held), removals, additions,
    moves, then attaches. Poses are world poses in ``after`` (the robot at
    ``after.q``), which is where the planner had the objects once the change
    happened. Names are visited in sorted order, so the result is deterministic.

    Args:
        before: The scene before the change.
        after: The scene after it.

    Returns:
        The operations, each one :class:`SceneChange`.
    """
    edits = _Edits()
    if before.objects is after.objects and before.attached is after.attached:
        return []  # one scene derived from the other by a motion: the same objects
    for name in sorted({*before.objects, *before.attached, *after.objects, *after.attached}):
        _diff_object(before, after, name, edits)
    return edits.ordered()


class _Edits:
    """Object edits collected per kind, merged into one add and one move."""

    def __init__(self) -> None:
        self.detach: list[SceneChange] = []
        self.remove: list[SceneChange] = []
        self.add: dict[str, dict[str, object]] = {}
        self.move: dict[str, PoseData] = {}
        self.attach: list[SceneChange] = []

    def ordered(self) -> list[SceneChange]:
        changes = [*self.detach, *self.remove]
        if self.add:
            changes.append(SceneChange.adding(self.add))
        if self.move:
            changes.append(SceneChange.moving(self.move))
        return [*changes, *self.attach]


def _diff_object(before: PlanningScene, after: PlanningScene, name: str, edits: _Edits) -> None:
    """The edits of one object: let go, then change in the world, then grasp again."""
    old_held, new_held = before.attached.get(name), after.attached.get(name)
    if old_held is not None and old_held == new_held:
        return
    current = before.objects.get(name)
    target = after.objects.get(name)
    if current is target and old_held is None and new_held is None:
        return  # the same world object (or none) in both
    if new_held is not None:
        target = new_held.object.with_pose(after.frame_pose(name))
    if old_held is not None:
        release = after.frame_pose(old_held.link) * old_held.object.pose
        stated = target.pose if target is not None and new_held is None else release
        edits.detach.append(SceneChange.detaching(name, old_held.link, pose_data(stated)))
        current = old_held.object.with_pose(release)
    if current is not None and target is None:
        edits.remove.append(SceneChange.removing(name))
    elif target is not None and (current is None or _body(current) != _body(target)):
        if current is not None:
            edits.remove.append(SceneChange.removing(name))
        edits.add[name] = object_to_dict(target)
    elif current is not None and target is not None and not _same(current, target):
        edits.move[name] = pose_data(target.pose)
    if new_held is not None:
        edits.attach.append(_attaching(after, name))


def _body(obj: CollisionObject) -> dict[str, object]:
    """An object's entry without its pose: shape and subframes."""
    entry = object_to_dict(obj)
    del entry["pose"]
    return entry


def _attaching(scene: PlanningScene, name: str) -> SceneChange:
    held = scene.attached[name]
    return SceneChange.attaching(
        name, held.link, sorted(held.touch_links), pose_data(scene.frame_pose(name))
    )


def _default(acm: AllowedCollisionMatrix, name: str) -> bool:
    return acm.defaults().get(name, False)


def acm_changes(
    before: AllowedCollisionMatrix, after: AllowedCollisionMatrix, names: Iterable[str]
) -> list[SceneChange]:
    """The allowed-collision edits that turn ``before`` into ``after`` for ``names``.

    A per-name default that changed is written as a wildcard pair
    (``[name, "*"]``), applied first, as ``allow_all`` / ``forbid_all`` are;
    then every explicit pair whose answer still differs is allowed or forbidden.
    Only pairs of ``names`` (the links and objects that exist after the change)
    are written: an entry about an object that is gone matters to nobody.

    Args:
        before: The matrix before the change.
        after: The matrix after it.
        names: The names a pair may hold.

    Returns:
        Up to four operations: wildcard allows, wildcard forbids, pair allows,
        pair forbids (each omitted when empty).
    """
    if before is after:
        return []
    known = set(names)
    star_allow: list[tuple[str, str]] = []
    star_forbid: list[tuple[str, str]] = []
    replay = before
    changed = sorted(set(before.defaults()) | set(after.defaults()))
    for name in changed:
        if name not in known or _default(before, name) == _default(after, name):
            continue  # explicit entries the edit dropped are compared pair by pair below
        if _default(after, name):
            star_allow.append((name, ANY))
            replay = replay.allow_all(name)
        else:
            star_forbid.append((name, ANY))
            replay = replay.forbid_all(name)
    # the defaults of every name in `known` now agree: only differing entries can differ
    pairs = replay.differing_pairs(after)
    allow: list[tuple[str, str]] = []
    forbid: list[tuple[str, str]] = []
    for a, b in sorted(pairs):
        if a not in known or b not in known:
            continue
        wanted = after.allowed(a, b)
        if replay.allowed(a, b) != wanted:
            (allow if wanted else forbid).append((a, b))
    changes: list[SceneChange] = []
    if star_allow:
        changes.append(SceneChange.allowing(star_allow))
    if star_forbid:
        changes.append(SceneChange.forbidding(star_forbid))
    if allow:
        changes.append(SceneChange.allowing(allow))
    if forbid:
        changes.append(SceneChange.forbidding(forbid))
    return changes


def scene_changes(before: PlanningScene, after: PlanningScene) -> list[SceneChange]:
    """Every edit from ``before`` to ``after``: objects first, then allowed collisions.

    The robot state is not a scene change (trajectories carry it). Objects come
    first so that collision pairs may name an object added by the same change.

    Args:
        before: The scene before the change.
        after: The scene after it.

    Returns:
        The operations in replay order; empty when only the robot state differs.
    """
    if before is after:
        return []
    names = [*after.links, *after.object_names()]
    return [*object_changes(before, after), *acm_changes(before.acm, after.acm, names)]
