"""The robot-aware merge function of ``merger`` containers (MTC Merger's merge).

The core's :class:`~taskc.core.Merger` stays robot-free and receives this from
the compiler. The children's motions (disjoint joints, all from one state, or
all to one state when planned backwards) become one motion: every child's path
runs over the same fraction of its length at the same time, the result is
time-parameterized with TOPPRA like every motion, and densely collision-checked
in the shared state's scene, under every child's path constraints (as the child
recorded them). The far end of the merged motion combines every
child's joint values and every child's scene changes.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from taskc.core import Marker, SubTrajectory
from taskc.core.merger import MergeError
from taskc.robot.model import RobotModel
from taskc.robot.trajectory import JointTrajectory
from taskc.scene import PlanningScene, SceneError
from taskc.scene.objects import AttachedObject, CollisionObject
from taskc.solvers.base import PlannerSettings
from taskc.solvers.finish import contact_markers
from taskc.stages._motion_merge import merge_paths

__all__ = ["combined_scene", "merge_motions"]


def _settings(part: SubTrajectory) -> PlannerSettings:
    """The scaling factors and check step of the planner that made ``part`` (else defaults)."""
    settings = getattr(getattr(part.creator, "planner", None), "settings", None)
    return settings if isinstance(settings, PlannerSettings) else PlannerSettings()


def _label(part: SubTrajectory) -> str:
    creator = part.creator
    return f"'{creator.name}'" if creator is not None else "a child"


def merge_motions(parts: Sequence[SubTrajectory], forward: bool = True) -> tuple[Any, Any]:
    """Merge the children's motions into one timed, checked motion and its far-side scene.

    Args:
        parts: One primitive solution per child, each with a JointTrajectory.
        forward: The children start at the same state (else they end at it).

    Returns:
        ``(trajectory, scene)``: the merged motion and the scene at its far end
        (its end forward, its start backward).

    Raises:
        MergeError: A part has no joint trajectory, joints overlap, timing
            fails, or the merged motion collides (naming the pair).
    """
    trajectories: list[JointTrajectory] = []
    owner: dict[str, str] = {}
    for part in parts:
        traj = part.trajectory
        if not isinstance(traj, JointTrajectory) or part.start is None or part.end is None:
            raise MergeError("only simple, valid joint trajectories can be merged")
        for name in traj.joint_names:
            if name in owner:
                raise MergeError(
                    f"overlapping joints: {name} is moved by {owner[name]} and {_label(part)}"
                )
            owner[name] = _label(part)
        trajectories.append(traj)
    shared = [(p.start if forward else p.end).scene for p in parts]  # type: ignore[union-attr]
    far = [(p.end if forward else p.start).scene for p in parts]  # type: ignore[union-attr]
    base: PlanningScene = shared[0]
    kept = [c for traj in trajectories for c in traj.path_constraints]
    constraints = [c for i, c in enumerate(kept) if c not in kept[:i]]
    merged = merge_paths(base, trajectories, [_settings(p) for p in parts], constraints)
    if merged.trajectory is None:
        markers: list[Marker] = []
        if merged.check is not None:
            markers = [Marker(m.kind, m.name, dict(m.data)) for m in contact_markers(merged.check)]
        what = "collides" if merged.check is not None and merged.check.pairs else "fails"
        raise MergeError(f"the merged motion {what}: {merged.comment}", merged.rejected, markers)
    timed = merged.trajectory
    row = timed.positions[-1] if forward else timed.positions[0]
    robot = base.robot
    assert isinstance(robot, RobotModel)
    q = np.array(base.q, dtype=float)
    for name, value in zip(timed.joint_names, row, strict=True):
        q[robot.joint_index(name)] = float(value)
    try:
        scene = combined_scene(base, list(zip(shared, far, strict=True)), q)
    except SceneError as exc:
        raise MergeError(f"the children's scene changes cannot be combined: {exc}") from None
    return timed, scene


def _entry(scene: PlanningScene, name: str) -> CollisionObject | AttachedObject | None:
    if name in scene.objects:
        return scene.objects[name]
    return scene.attached.get(name)


def combined_scene(
    base: PlanningScene, changes: Sequence[tuple[PlanningScene, PlanningScene]], q: np.ndarray
) -> PlanningScene:
    """``base`` at ``q`` with every ``(before, after)`` pair's object and ACM changes applied.

    An object one child adds, removes, moves, attaches or detaches takes that
    child's end version; an allowed-collision entry or default one child
    changes takes that child's value.

    Raises:
        SceneError: Two children change the same object.
    """
    scene = base.with_state(q)
    changed_by: dict[str, int] = {}
    for index, (before, after) in enumerate(changes):
        names = {*before.objects, *before.attached, *after.objects, *after.attached}
        for name in sorted(names):
            old, new = _entry(before, name), _entry(after, name)
            if old == new:
                continue
            if name in changed_by:
                raise SceneError(f"two children change object '{name}'")
            changed_by[name] = index
            if name in scene.attached:
                scene = scene.detach(name)
            if name in scene.objects:
                scene = scene.without_object(name)
            if isinstance(new, AttachedObject):
                scene = scene.with_attached(new)
            elif isinstance(new, CollisionObject):
                scene = scene.with_object(new)
        if after.acm == before.acm:
            continue
        acm = scene.acm
        old_defaults = before.acm.defaults()
        for name, allowed in after.acm.defaults().items():
            if old_defaults.get(name) != allowed:
                acm = acm.allow_all(name) if allowed else acm.forbid_all(name)
        old_entries = {(a, b): v for a, b, v in before.acm.entries()}
        for a, b, allowed in after.acm.entries():
            if old_entries.get((a, b)) != allowed:
                acm = acm.allow(a, b) if allowed else acm.forbid(a, b)
        scene = scene.with_acm(acm)
    return scene
