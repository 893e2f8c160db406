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
from taskc.spec.scene import SceneObject, SceneSpec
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
) -> PlanningScene:
    """The planning scene of a scene spec at joint state ``q``.

    Args:
        robot: The robot model.
        spec: The validated scene (None: no objects).
        q: The joint state frames are resolved at (None: the robot's neutral state).
        path: Where the scene is in the task file, e.g. ``("scene",)``.
        base_dir: The directory relative mesh paths are resolved against.
        locate: Makes a located diagnostic (``LoadedTask.diagnostic``).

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
    errors.raise_if_any()
    return scene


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
