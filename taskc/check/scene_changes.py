"""Replaying the scene changes of a solution file on a planning scene."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin

from taskc.check.report import FindingKind
from taskc.check.tolerances import CheckOptions
from taskc.errors import ConfigError
from taskc.record.solution_model import PoseData, SceneChange
from taskc.scene import PlanningScene, SceneError
from taskc.scene.serialize import apply_collision_pairs, object_from_dict, pose_from_dict

Issue = tuple[FindingKind, str]


def _resolve(scene: PlanningScene, pose: PoseData, path: str) -> pin.SE3:
    frame, local = pose_from_dict(pose.model_dump(exclude_none=True), path)
    return scene.frame_pose(frame) * local


def pose_difference(a: pin.SE3, b: pin.SE3) -> tuple[float, float]:
    """Translation (m) and rotation angle (rad) between two poses."""
    delta = a.actInv(b)
    return float(np.linalg.norm(delta.translation)), float(np.linalg.norm(pin.log3(delta.rotation)))


def _compare(
    scene: PlanningScene,
    name: str,
    stated: PoseData,
    actual: pin.SE3,
    what: str,
    options: CheckOptions,
    path: str,
) -> list[Issue]:
    expected = _resolve(scene, stated, path)
    metres, radians = pose_difference(expected, actual)
    if metres <= options.pose_tolerance_m and radians <= options.pose_tolerance_rad:
        return []
    return [
        (
            "attached_object",
            f"{what} '{name}' is at {_xyz(actual)}, but the file says {_xyz(expected)} "
            f"(off by {_small(metres)} m, {_small(radians)} rad; tolerance "
            f"{options.pose_tolerance_m:g} m, {options.pose_tolerance_rad:g} rad)",
        )
    ]


def _small(value: float) -> str:
    return f"{0.0 if abs(value) < 1e-9 else value:.3g}"


def _xyz(pose: pin.SE3) -> str:
    return "[" + ", ".join(f"{v:.4f}" for v in pose.translation) + "]"


def apply_change(
    scene: PlanningScene,
    change: SceneChange,
    options: CheckOptions,
    path: str,
    base_dir: Path,
) -> tuple[PlanningScene, list[Issue]]:
    """Apply one scene change; the scene after it and what was wrong.

    Attach fixes the object's pose relative to the link at the current state
    (and, when the file states the object's world pose, checks it against the
    replayed one); detach leaves the object where the link holds it (and checks
    the stated release pose against link pose × relative pose).

    Args:
        scene: The scene at the current robot state.
        change: The change.
        options: Tolerances.
        path: The JSON path of the change, for errors in its contents.
        base_dir: Where relative mesh paths are resolved.

    Returns:
        The new scene (unchanged when the change cannot be applied) and issues.
    """
    try:
        return _apply(scene, change, options, path, base_dir)
    except SceneError as exc:
        return scene, [("scene_change", f"{change.kind} failed: {exc}")]
    except ConfigError as exc:
        return scene, [("scene_change", f"{change.kind} failed: {_config_text(exc)}")]


def _config_text(error: ConfigError) -> str:
    return "; ".join(f"{d.path}: {d.message}" if d.path else d.message for d in error.diagnostics)


def _apply(
    scene: PlanningScene, change: SceneChange, options: CheckOptions, path: str, base_dir: Path
) -> tuple[PlanningScene, list[Issue]]:
    issues: list[Issue] = []
    if change.attach is not None:
        name, link = change.attach, change.link or ""
        if change.pose is not None and name in scene.objects:
            where = f"{path}.pose"
            issues += _compare(
                scene, name, change.pose, scene.objects[name].pose, "attach:", options, where
            )
        return scene.attach(name, link, change.touch_links or ()), issues
    if change.detach is not None:
        name = change.detach
        held = scene.attached.get(name)
        if held is not None and change.link is not None and held.link != change.link:
            issues.append(
                ("scene_change", f"detach: '{name}' is held by {held.link}, not {change.link}")
            )
        if held is not None and change.pose is not None:
            where = f"{path}.pose"
            actual = scene.frame_pose(name)
            issues += _compare(scene, name, change.pose, actual, "detach:", options, where)
        return scene.detach(name), issues
    if change.allow_collisions is not None:
        pairs = [(a, b) for a, b in change.allow_collisions]
        return apply_collision_pairs(scene, pairs, True), issues
    if change.forbid_collisions is not None:
        pairs = [(a, b) for a, b in change.forbid_collisions]
        return apply_collision_pairs(scene, pairs, False), issues
    if change.add_object is not None:
        for name, entry in change.add_object.items():
            if name in scene.objects or name in scene.attached:
                issues.append(("scene_change", f"add_object: '{name}' is already in the scene"))
                continue
            where = f"{path}.add_object.{name}"
            obj = object_from_dict(scene, name, entry, where, base_dir=base_dir)
            scene = scene.with_object(obj)
        return scene, issues
    if change.remove_object is not None:
        return scene.without_object(change.remove_object), issues
    assert change.move_object is not None
    for name, pose in change.move_object.items():
        where = f"{path}.move_object.{name}"
        scene = scene.move_object(name, _resolve(scene, pose, where))
    return scene, issues
