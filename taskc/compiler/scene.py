"""Planning scenes built from a task's typed scene spec; each error points at its YAML node.

The schema has validated the scene already (shapes, numbers, quaternions), so this
only builds: shapes and poses from the spec models, world objects placed in the
order their frames need (an object may sit on another one), and frames resolved
at the scene's joint state. What the schema cannot see (a missing mesh file, a
frame unknown to the robot, objects whose frames lead back to themselves) is
reported as a :class:`~taskc.errors.Diagnostic` at the ``FILE:LINE:COL`` of the
offending node; ``taskc validate`` reports the frame cycles too
(:meth:`~taskc.spec.scene.SceneSpec.placement`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from taskc.compiler import convert
from taskc.errors import ConfigError, Diagnostic
from taskc.scene import PlanningScene, SceneError
from taskc.scene.objects import CollisionObject
from taskc.scene.shapes import Box, Cylinder, Mesh, Shape, Sphere
from taskc.spec.scene import HeldObjects, SceneObject, SceneSpec
from taskc.spec.source import YamlPath

Locate = Callable[[YamlPath, str], Diagnostic]
"""Makes the diagnostic of a message at a YAML path (``LoadedTask.diagnostic``)."""


def shape(obj: SceneObject, base_dir: Path) -> Shape:
    """The shape of a scene object; a relative mesh path is resolved against ``base_dir``.

    Raises:
        SceneError: The mesh file does not exist or cannot be read.
    """
    if obj.box is not None:
        x, y, z = obj.box
        return Box((x, y, z))
    if obj.cylinder is not None:
        return Cylinder(obj.cylinder.radius, obj.cylinder.height)
    if obj.sphere is not None:
        return Sphere(obj.sphere.radius)
    assert obj.mesh is not None  # the schema requires exactly one shape
    path = Path(obj.mesh.file).expanduser()
    resolved = path if path.is_absolute() else base_dir / path
    if not resolved.is_file():
        raise SceneError(f"mesh file '{obj.mesh.file}' not found (looked for '{resolved}')")
    x, y, z = obj.mesh.scale
    return Mesh(str(resolved), (x, y, z))


def collision_object(name: str, obj: SceneObject, base_dir: Path) -> CollisionObject:
    """The object with its pose relative to ``obj.pose.frame`` (not yet placed).

    Raises:
        SceneError: The shape cannot be made (e.g. an unreadable mesh).
    """
    subframes = {sub: convert.se3(pose) for sub, pose in obj.subframes.items()}
    return CollisionObject(name, shape(obj, base_dir), convert.se3(obj.pose), subframes)


def _shape_path(where: YamlPath, obj: SceneObject) -> YamlPath:
    """The node of an object's shape: ``mesh.file`` for a mesh, else the shape key."""
    return (*where, "mesh", "file") if obj.mesh is not None else (*where, obj.shape)


class _Errors:
    """Collects located diagnostics so that every problem is reported at once."""

    def __init__(self, locate: Locate) -> None:
        self.locate = locate
        self.found: list[Diagnostic] = []

    def add(self, path: YamlPath, message: str) -> None:
        self.found.append(self.locate(path, message))

    def raise_if_any(self) -> None:
        if self.found:
            raise ConfigError(self.found)


def _place(
    scene: PlanningScene, spec: SceneSpec, path: YamlPath, base_dir: Path, errors: _Errors
) -> PlanningScene:
    """Add the world objects, each after the object its frame names (``spec.placement``)."""
    order, problems = spec.placement()
    for name, message in problems.items():
        errors.add((*path, name, "pose", "frame"), message)
    for name in order:
        obj, where = spec.objects[name], (*path, name)
        try:
            made = collision_object(name, obj, base_dir)
        except SceneError as exc:
            errors.add(_shape_path(where, obj), str(exc))
            continue
        try:
            world = scene.frame_pose(obj.pose.frame) * made.pose
        except SceneError as exc:
            errors.add((*where, "pose", "frame"), str(exc))
            continue
        try:
            scene = scene.with_object(made.with_pose(world))
        except SceneError as exc:
            errors.add(where, str(exc))
    return scene


def build_scene(
    robot: Any,
    spec: SceneSpec | None,
    q: Iterable[float] | None,
    *,
    path: YamlPath,
    base_dir: str | Path,
    locate: Locate,
    held: tuple[YamlPath, HeldObjects] | None = None,
) -> PlanningScene:
    """The planning scene of a scene spec at joint state ``q``.

    Args:
        robot: The robot model.
        spec: The validated scene (None: no objects).
        q: The joint state frames are resolved at (None: the robot's neutral state).
        path: Where the scene is in the task file, e.g. ``("scene",)``.
        base_dir: The directory relative mesh paths are resolved against.
        locate: Makes a located diagnostic (``LoadedTask.diagnostic``).
        held: The objects held at the start and the path of their mapping
            (``TaskSpec.held_at_start``); default: the scene's own ``attached``.

    Raises:
        ConfigError: Every object that cannot be placed, each at its node.
    """
    errors = _Errors(locate)
    try:
        scene = PlanningScene(robot, q)
    except SceneError as exc:
        raise ConfigError([locate(path, str(exc))]) from None
    if spec is not None:
        scene = _place(scene, spec, (*path, "objects"), Path(base_dir), errors)
        where, objects = held if held is not None else ((*path, "attached"), spec.attached)
        scene = _hold(scene, objects, where, errors)
        scene = _allow_listed(scene, spec, path, errors)
    errors.raise_if_any()
    return scene


def _hold(
    scene: PlanningScene, held: HeldObjects, path: YamlPath, errors: _Errors
) -> PlanningScene:
    """Attach the objects held at the start, where they are (``path``: their mapping)."""
    for name, entry in held.items():
        link, touch = (entry, ()) if isinstance(entry, str) else (entry.link, entry.touch_links)
        if name not in scene.objects:
            continue  # not a scene object (validate says so), or it could not be placed
        try:
            scene = scene.attach(name, link, touch)
        except SceneError as exc:
            errors.add((*path, name), str(exc))
    return scene


def _allow_listed(
    scene: PlanningScene, spec: SceneSpec, path: YamlPath, errors: _Errors
) -> PlanningScene:
    """Allow the listed contacts; wildcard pairs first, as ``allow_all`` drops explicit entries."""
    pairs = sorted(enumerate(spec.allowed_collisions), key=lambda item: ANY not in item[1])
    for i, (first, second) in pairs:
        expanded = [
            (a, b) for a in _collision_links(scene, first) for b in _collision_links(scene, second)
        ]
        try:
            scene = _allow(scene, expanded)
        except SceneError as exc:
            errors.add((*path, "allowed_collisions", i), str(exc))
    return scene


ANY = "*"
"""In an allowed-collision pair: everything."""


def _allow(scene: PlanningScene, pairs: list[tuple[str, str]]) -> PlanningScene:
    for a, b in pairs:
        if a == ANY and b == ANY:
            scene = scene.allow_all([*scene.links, *scene.object_names()])
        elif ANY in (a, b):
            scene = scene.allow_all(b if a == ANY else a)
        else:
            scene = scene.allow(a, b)
    return scene


def _collision_links(scene: PlanningScene, name: str) -> list[str]:
    """A link, object or ``*`` as itself; a group or end effector as its links."""
    robot: Any = scene.robot
    if name in scene.links or name in scene.objects or name in scene.attached or name == ANY:
        return [name]
    if name in robot.end_effectors:
        return list(robot.end_effectors[name].links)
    if name in robot.groups:
        return list(robot.groups[name].links)
    return [name]


def placed_object(
    scene: PlanningScene,
    name: str,
    obj: SceneObject,
    *,
    path: YamlPath,
    base_dir: str | Path,
    locate: Locate,
) -> CollisionObject:
    """An object a stage adds, its pose resolved in the world frame of ``scene``.

    Raises:
        ConfigError: Its shape cannot be made or its frame is unknown, located at ``path``.
    """
    try:
        made = collision_object(name, obj, Path(base_dir))
    except SceneError as exc:
        raise ConfigError([locate(_shape_path(path, obj), str(exc))]) from None
    try:
        return made.with_pose(scene.frame_pose(obj.pose.frame) * made.pose)
    except SceneError as exc:
        raise ConfigError([locate((*path, "pose", "frame"), str(exc))]) from None
