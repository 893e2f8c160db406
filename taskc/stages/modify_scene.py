"""ModifyScene: add, remove, move, attach, detach objects and edit allowed collisions."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, TypeAlias

import pinocchio as pin

from taskc.core.cost import CostFunction, CostTerm
from taskc.core.flags import Direction
from taskc.core.propagating import PropagatingEitherWay
from taskc.core.solution import SubTrajectory
from taskc.core.state import InterfaceState
from taskc.errors import TaskcError, unknown_name
from taskc.scene import CollisionObject, PlanningScene
from taskc.stages._gen_common import (
    collision_markers,
    declare_marker_ns,
    error_text,
    pairs_text,
    penetrating_pairs,
    robot_of,
    scene_of,
    with_cost,
)
from taskc.stages.frames import FramePose

__all__ = ["Attach", "Collisions", "Detach", "ModifyScene", "SceneCallback"]

Names: TypeAlias = str | Sequence[str]
SceneCallback: TypeAlias = Callable[[PlanningScene, dict[str, Any]], PlanningScene]
"""A user edit ``(scene, state properties) -> new scene``, applied last (MTC's callback)."""


def _names(value: Names) -> tuple[str, ...]:
    return (value,) if isinstance(value, str) else tuple(value)


@dataclass(frozen=True)
class Attach:
    """Attach ``objects`` to robot ``link`` (they then move with it)."""

    objects: tuple[str, ...]
    link: str


@dataclass(frozen=True)
class Detach:
    """Detach ``objects`` from the robot (``link``, if given, is needed to invert it)."""

    objects: tuple[str, ...]
    link: str | None = None


@dataclass(frozen=True)
class Collisions:
    """Objects or links on one side, names on the other (None: everything).

    Names may be links, objects, groups or end effectors (expanded to their links).
    """

    objects: tuple[str, ...]
    with_: tuple[str, ...] | None = None


def _field(value: Any, key: str, default: Any = None) -> Any:
    """``value[key]`` of a mapping, else the attribute (a spec model), else ``default``."""
    if isinstance(value, Mapping):
        return value.get(key, default)
    return getattr(value, key, default)


def _as_attach(value: Any) -> Attach:
    if isinstance(value, Attach):
        return value
    if isinstance(value, tuple):
        objects, link = value
        return Attach(_names(objects), str(link))
    return Attach(_names(_field(value, "object")), str(_field(value, "link")))


def _as_detach(value: Any) -> Detach:
    if isinstance(value, Detach):
        return value
    if isinstance(value, str | tuple):
        return Detach(_names(value))
    return Detach(_names(_field(value, "object")), _field(value, "link"))


def _as_collisions(value: Any) -> Collisions:
    if isinstance(value, Collisions):
        return value
    if isinstance(value, tuple):
        first, *rest = value
        other = rest[0] if rest else None
    else:
        first = _field(value, "object")
        other = _field(value, "with", _field(value, "with_"))
    return Collisions(_names(first), None if other is None else _names(other))


def _list(value: Any, convert: Callable[[Any], Any]) -> list[Any]:
    """One operation (a dataclass, mapping, spec model, str or tuple) or a list of them."""
    if value is None:
        return []
    if isinstance(value, list):
        return [convert(v) for v in value]
    return [convert(value)]


Edit: TypeAlias = Callable[[PlanningScene], PlanningScene]


class ModifyScene(PropagatingEitherWay):
    """Edits the planning scene between two stages (MTC ModifyPlanningScene).

    Edits apply in MTC's order: add, remove, move objects; attach, detach; allow,
    forbid collisions; then the callback. Propagating backward (from the state
    after the edit), the inverse edits apply in reverse order: attach ↔ detach,
    allow ↔ forbid, add → remove; remove and move cannot be inverted (the removed
    object and the old pose are unknown) and give failures. After the edits the
    robot state is collision-checked: ``"in collision: object – panda_link7"`` with a
    collision marker per pair. A scene error (unknown object or link) is a failure
    with its message.

    Args:
        name: The stage's name.
        add: Objects to add: ``{name: CollisionObject}`` or CollisionObjects.
        remove: Objects to remove.
        move: New poses ``{name: FramePose | pin.SE3}``.
        attach: ``Attach``, ``{object, link}``, a tuple ``(objects, link)``, or a list
            of them.
        detach: ``Detach``, ``{object[, link]}``, a name or tuple of names, or a list
            of them.
        allow_collisions: ``Collisions``, ``{object, with}``, a tuple
            ``(objects, with)``, or a list of them; ``with`` None allows everything.
        forbid_collisions: As ``allow_collisions``.
        callback: ``(scene, state properties) -> scene``, applied last (forward only).
        direction: FORWARD, BACKWARD, or None (resolved from the neighbours).
        marker_ns: Namespace of the markers (default: the name).
        cost: The cost term (YAML ``cost``; a CostTerm, callable or constant).
        **kwargs: Passed on to ``Stage``.
    """

    def __init__(
        self,
        name: str = "modify planning scene",
        *,
        add: Mapping[str, CollisionObject] | Iterable[CollisionObject] | None = None,
        remove: Names | None = None,
        move: Mapping[str, FramePose | pin.SE3] | None = None,
        attach: Any = None,
        detach: Any = None,
        allow_collisions: Any = None,
        forbid_collisions: Any = None,
        callback: SceneCallback | None = None,
        direction: Direction | None = None,
        marker_ns: str | None = None,
        cost: CostTerm | CostFunction | float | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(name, direction, **with_cost(cost, kwargs))
        declare_marker_ns(self, marker_ns)
        self.added: list[CollisionObject] = []
        if add is not None:
            objects = add.items() if isinstance(add, Mapping) else ((o.name, o) for o in add)
            for key, obj in objects:
                self.add_object(
                    obj
                    if obj.name == key
                    else CollisionObject(key, obj.shape, obj.pose, obj.subframes)
                )
        self.removed: list[str] = list(_names(remove)) if remove is not None else []
        self.moved: dict[str, FramePose] = {}
        for key, pose in (move or {}).items():
            self.move_object(key, pose)
        self.attached: list[Attach] = _list(attach, _as_attach)
        self.detached: list[Detach] = _list(detach, _as_detach)
        self.allowed: list[Collisions] = _list(allow_collisions, _as_collisions)
        self.forbidden: list[Collisions] = _list(forbid_collisions, _as_collisions)
        self.callback = callback

    # ------------------------------------------------------------- MTC's API
    def add_object(self, obj: CollisionObject) -> None:
        """Add ``obj`` (pose in the world)."""
        self.added.append(obj)

    def remove_object(self, name: str) -> None:
        """Remove world object ``name``."""
        self.removed.append(name)

    def move_object(self, name: str, pose: FramePose | pin.SE3) -> None:
        """Move world object ``name`` to ``pose``."""
        self.moved[name] = pose if isinstance(pose, FramePose) else FramePose("world", pose)

    def attach_object(self, objects: Names, link: str) -> None:
        """Attach ``objects`` to ``link``."""
        self.attached.append(Attach(_names(objects), link))

    def detach_object(self, objects: Names, link: str | None = None) -> None:
        """Detach ``objects`` (from ``link``)."""
        self.detached.append(Detach(_names(objects), link))

    def allow_collisions(
        self, first: Names, second: Names | None = None, allow: bool = True
    ) -> None:
        """Allow (or forbid) collisions of ``first`` with ``second`` (None: everything)."""
        entry = Collisions(_names(first), None if second is None else _names(second))
        (self.allowed if allow else self.forbidden).append(entry)

    def set_callback(self, callback: SceneCallback) -> None:
        """Apply ``callback(scene, properties)`` after the other edits."""
        self.callback = callback

    # ----------------------------------------------------------------- edits
    def edits(self, *, backward: bool) -> list[tuple[str, Edit]]:
        """``(description, edit)`` in application order; backward: the inverses, reversed.

        Raises:
            ValueError: An edit cannot be inverted (backward only).
        """
        forward: list[tuple[str, Edit, Edit | str]] = []
        for obj in self.added:
            forward.append((f"add '{obj.name}'", _add(obj), _remove(obj.name)))
        for name in self.removed:
            forward.append(
                (f"remove '{name}'", _remove(name), f"cannot apply remove of '{name}' backwards")
            )
        for name, pose in self.moved.items():
            forward.append(
                (f"move '{name}'", _move(name, pose), f"cannot apply move of '{name}' backwards")
            )
        for op in self.attached:
            for name in op.objects:
                forward.append((f"attach '{name}'", _attach(name, op.link), _detach(name)))
        for dop in self.detached:
            for name in dop.objects:
                inverse: Edit | str = (
                    _attach(name, dop.link)
                    if dop.link is not None
                    else f"cannot apply detach of '{name}' backwards without its link"
                )
                forward.append((f"detach '{name}'", _detach(name, dop.link), inverse))
        for cop in self.allowed:
            forward.append(("allow collisions", _acm(cop, True), _acm(cop, False)))
        for cop in self.forbidden:
            forward.append(("forbid collisions", _acm(cop, False), _acm(cop, True)))
        if not backward:
            return [(what, edit) for what, edit, _ in forward]
        out: list[tuple[str, Edit]] = []
        for what, _, inverse in reversed(forward):
            if isinstance(inverse, str):
                raise ValueError(inverse)
            out.append((f"undo {what}", inverse))
        return out

    def apply(
        self, scene: PlanningScene, properties: dict[str, Any], *, backward: bool
    ) -> PlanningScene:
        """The scene after the edits (or their inverses).

        Raises:
            ValueError: An edit cannot be inverted, or the callback is used backward.
            TaskcError: An edit names an unknown object, link, group or end effector.
        """
        for what, edit in self.edits(backward=backward):
            try:
                scene = edit(scene)
            except TaskcError as exc:
                raise TaskcError(f"{what}: {error_text(exc)}") from None
        if self.callback is not None:
            if backward:
                raise ValueError("cannot apply the callback backwards")
            scene = self.callback(scene, properties)
        return scene

    # ----------------------------------------------------------- propagation
    def _result(
        self, state: InterfaceState, *, backward: bool
    ) -> tuple[PlanningScene, SubTrajectory]:
        scene = scene_of(state.scene)
        try:
            new = self.apply(scene, state.properties, backward=backward)
        except (TaskcError, ValueError) as exc:
            text = error_text(exc) if isinstance(exc, TaskcError) else str(exc)
            return scene, SubTrajectory.failure(text)
        pairs = penetrating_pairs(new)
        if pairs:
            failure = SubTrajectory.failure(f"in collision: {pairs_text(pairs)}")
            failure.markers.extend(collision_markers(pairs))
            return new, failure
        return new, SubTrajectory(cost=0.0)

    def compute_forward(self, start: InterfaceState) -> None:
        """Apply the edits to the start scene."""
        scene, solution = self._result(start, backward=False)
        self.send_forward(start, InterfaceState(scene), solution)

    def compute_backward(self, end: InterfaceState) -> None:
        """Apply the inverse edits to the end scene."""
        scene, solution = self._result(end, backward=True)
        self.send_backward(InterfaceState(scene), end, solution)


def _add(obj: CollisionObject) -> Edit:
    return lambda scene: scene.with_object(obj)


def _remove(name: str) -> Edit:
    return lambda scene: scene.without_object(name)


def _move(name: str, pose: FramePose) -> Edit:
    return lambda scene: scene.move_object(name, pose.resolve(scene))


def _attach(name: str, link: str) -> Edit:
    return lambda scene: scene.attach(name, link)


def _detach(name: str, link: str | None = None) -> Edit:
    def edit(scene: PlanningScene) -> PlanningScene:
        held = scene.attached.get(name)
        if link is not None and held is not None and held.link != link:
            raise TaskcError(f"object '{name}' is attached to '{held.link}', not to '{link}'")
        return scene.detach(name)

    return edit


def expand_names(scene: PlanningScene, names: Iterable[str]) -> list[str]:
    """Links and objects for ``names``: end effectors and groups become their links.

    An end effector named like one of its links (Baxter's ``right_gripper``)
    means the whole end effector: all its links.

    Raises:
        TaskcError: A name is no link, object, end effector or group.
    """
    robot = robot_of(scene)
    objects = set(scene.objects) | set(scene.attached)
    out: list[str] = []
    for name in names:
        if name in robot.end_effectors and name not in objects:
            out.extend(robot.end_effectors[name].links)
            if name in scene.links and name not in robot.end_effectors[name].links:
                out.append(name)
        elif name in scene.links or name in objects:
            out.append(name)
        elif name in robot.end_effectors:
            out.extend(robot.end_effectors[name].links)
        elif name in robot.groups:
            out.extend(robot.groups[name].links)
        else:
            choices = [*sorted(scene.links), *sorted(objects), *robot.end_effectors, *robot.groups]
            raise TaskcError(unknown_name("link, object, end effector or group", name, choices))
    return out


def _acm(op: Collisions, allow: bool) -> Edit:
    def edit(scene: PlanningScene) -> PlanningScene:
        first = expand_names(scene, op.objects)
        if op.with_ is None:
            return scene.allow_all(first) if allow else scene.forbid_all(first)
        second = expand_names(scene, op.with_)
        return scene.allow(first, second) if allow else scene.forbid(first, second)

    return edit
