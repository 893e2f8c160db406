"""Planning scenes to and from the plain-data form of task files and solution files.

The form (JSON or YAML; units m and rad)::

    objects:                      # world objects by name
      table:  {box: [0.4, 0.5, 0.1], pose: {frame: world, xyz: [0.5, -0.25, -0.05],
                                            quat: [0, 0, 0, 1]}}
      object: {cylinder: {radius: 0.02, height: 0.25}, pose: {xyz: [...], rpy: [...]}}
      ball:   {sphere: {radius: 0.03}, pose: {frame: table, xyz: [0, 0, 0.08]}}
      part:   {mesh: {file: part.stl, scale: [1, 1, 1]}, subframes: {tip: {xyz: [...]}}}
    attached:                     # objects held by robot links, by name
      bottle: {cylinder: {...}, pose: {frame: panda_link8, ...}, link: panda_link8,
               touch_links: [panda_leftfinger, panda_rightfinger]}
    allowed_collisions: [[object, panda_hand], [ball, "*"]]
    forbidden_collisions: [[panda_link0, panda_link1]]

A pose is ``{frame, xyz, quat: [x, y, z, w]}`` or ``{frame, xyz, rpy}``; ``frame``
defaults to ``world`` (for an attached object: its link) and may name a robot
link or tool frame, another object, or ``object/subframe``, resolved at the
scene's joint state. A mesh is ``{mesh: {file, scale}}`` (the task language's
form, which :func:`scene_to_dict` writes) or ``{mesh: FILE, scale: [...]}``.
Subframe poses are relative to their object. ``"*"`` in a collision pair
stands for everything. Collision pairs are on top of the robot's SRDF-disabled
pairs, which are never written.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin

from taskc.errors import ConfigError, Diagnostic, unknown_name
from taskc.scene.errors import SceneError
from taskc.scene.objects import AttachedObject, CollisionObject
from taskc.scene.robot_info import WORLD_FRAME
from taskc.scene.scene import PlanningScene
from taskc.scene.shapes import Box, Cylinder, Mesh, Shape, Sphere
from taskc.scene.world import RobotLike

ANY = "*"
"""The wildcard of a collision pair: ``[name, "*"]`` allows (forbids) ``name`` with everything."""

QUAT_TOLERANCE = 1e-3
"""How far from 1 the norm of a quaternion may be; it is normalized."""

SHAPE_KEYS = ("box", "cylinder", "sphere", "mesh")
_POSE_KEYS = {"frame", "xyz", "quat", "rpy"}
_OBJECT_KEYS = {*SHAPE_KEYS, "pose", "subframes", "scale"}
_ATTACHED_KEYS = {*_OBJECT_KEYS, "link", "touch_links"}
_SCENE_KEYS = ("objects", "attached", "allowed_collisions", "forbidden_collisions")


# ------------------------------------------------------------------------ writing


def _floats(values: Iterable[float]) -> list[float]:
    return [float(v) for v in values]


def pose_to_dict(pose: pin.SE3, frame: str = WORLD_FRAME) -> dict[str, Any]:
    """``{frame, xyz, quat}`` of ``pose`` (quaternion ``[x, y, z, w]`` with ``w >= 0``)."""
    xyzquat = np.asarray(pin.SE3ToXYZQUAT(pose), dtype=float)
    quat = xyzquat[3:]
    if quat[3] < 0.0:
        quat = -quat
    return {"frame": frame, "xyz": _floats(xyzquat[:3]), "quat": _floats(quat)}


def _offset_to_dict(pose: pin.SE3) -> dict[str, Any]:
    data = pose_to_dict(pose)
    del data["frame"]
    return data


def shape_to_dict(shape: Shape) -> dict[str, Any]:
    """The shape entry of an object: ``{box: [...]}``, ``{cylinder: {...}}``, ..."""
    if isinstance(shape, Box):
        return {"box": _floats(shape.size)}
    if isinstance(shape, Cylinder):
        return {"cylinder": {"radius": shape.radius, "height": shape.height}}
    if isinstance(shape, Sphere):
        return {"sphere": {"radius": shape.radius}}
    return {"mesh": {"file": shape.path, "scale": _floats(shape.scale)}}


def object_to_dict(obj: CollisionObject, frame: str = WORLD_FRAME) -> dict[str, Any]:
    """One object: its shape, its pose (in ``frame``) and its subframes, if any."""
    data = shape_to_dict(obj.shape)
    data["pose"] = pose_to_dict(obj.pose, frame)
    if obj.subframes:
        data["subframes"] = {name: _offset_to_dict(p) for name, p in sorted(obj.subframes.items())}
    return data


def _acm_to_lists(scene: PlanningScene) -> tuple[list[list[str]], list[list[str]]]:
    """Allowed and forbidden pairs beyond the robot's default matrix."""
    base = PlanningScene(scene.robot).acm
    acm = scene.acm
    defaults = acm.defaults()
    allowed = [[name, ANY] for name, on in sorted(defaults.items()) if on]
    forbidden = [[name, ANY] for name, on in sorted(defaults.items()) if not on]
    base_entries = {(a, b): v for a, b, v in base.entries()}
    for a, b, value in acm.entries():
        unchanged = base_entries.get((a, b)) == value
        if unchanged and a not in defaults and b not in defaults:
            continue
        (allowed if value else forbidden).append([a, b])
    return allowed, forbidden


def scene_to_dict(scene: PlanningScene) -> dict[str, Any]:
    """The plain-data form of ``scene`` (see the module docstring); JSON-serializable.

    World object poses are written in the world frame, attached object poses in
    their link's frame. The joint state is not part of the form. Empty sections
    are left out, except ``objects``.
    """
    data: dict[str, Any] = {
        "objects": {name: object_to_dict(obj) for name, obj in sorted(scene.objects.items())}
    }
    if scene.attached:
        held: dict[str, Any] = {}
        for name, att in sorted(scene.attached.items()):
            entry = object_to_dict(att.object, att.link)
            entry["link"] = att.link
            touch = sorted(att.touch_links - {att.link})
            if touch:
                entry["touch_links"] = touch
            held[name] = entry
        data["attached"] = held
    allowed, forbidden = _acm_to_lists(scene)
    if allowed:
        data["allowed_collisions"] = allowed
    if forbidden:
        data["forbidden_collisions"] = forbidden
    return data


# ------------------------------------------------------------------------ reading


class _Errors:
    """Collects diagnostics so that every problem of the input is reported at once."""

    def __init__(self, file: str) -> None:
        self.file = file
        self.found: list[Diagnostic] = []

    def add(self, path: str, message: str) -> None:
        self.found.append(Diagnostic(self.file, 0, 0, path, message))

    def raise_if_any(self) -> None:
        if self.found:
            raise ConfigError(self.found)


def _number_list(value: Any, size: int, what: str, path: str, errors: _Errors) -> list[float]:
    ok = isinstance(value, list | tuple) and len(value) == size
    ok = ok and all(isinstance(v, int | float) and not isinstance(v, bool) for v in value)
    if not ok or not all(math.isfinite(float(v)) for v in value):
        errors.add(path, f"expected {what}: {size} finite numbers, got {value!r}")
        return []
    return [float(v) for v in value]


def _number(value: Any, what: str, path: str, errors: _Errors) -> float | None:
    if isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value):
        return float(value)
    errors.add(path, f"expected {what}, got {value!r}")
    return None


def _mapping(value: Any, path: str, errors: _Errors, what: str) -> Mapping[str, Any] | None:
    if not isinstance(value, Mapping):
        errors.add(path, f"expected {what} (a mapping), got {type(value).__name__}")
        return None
    return value


def _unknown_keys(data: Mapping[str, Any], allowed: set[str], path: str, errors: _Errors) -> None:
    for key in data:
        if key not in allowed:
            errors.add(f"{path}.{key}", unknown_name("key", str(key), allowed))


def _rotation(data: Mapping[str, Any], path: str, errors: _Errors) -> Any:
    if "quat" in data and "rpy" in data:
        errors.add(f"{path}.quat", "give the rotation as rpy or as quat, not both")
        return None
    if "quat" in data:
        quat = _number_list(data["quat"], 4, "a quaternion [x, y, z, w]", f"{path}.quat", errors)
        if not quat:
            return None
        norm = float(np.linalg.norm(quat))
        if abs(norm - 1.0) > QUAT_TOLERANCE:
            errors.add(f"{path}.quat", f"quat must be a unit quaternion; its norm is {norm:.4g}")
            return None
        x, y, z, w = (v / norm for v in quat)
        return pin.Quaternion(w, x, y, z).toRotationMatrix()
    if "rpy" in data:
        rpy = _number_list(data["rpy"], 3, "[roll, pitch, yaw] in rad", f"{path}.rpy", errors)
        return pin.rpy.rpyToMatrix(*rpy) if rpy else None
    return np.eye(3)


def pose_from_dict(
    data: Any, path: str = "pose", default_frame: str = WORLD_FRAME, *, file: str = ""
) -> tuple[str, pin.SE3]:
    """Read ``{frame, xyz, quat|rpy}``: the frame's name and the pose in that frame.

    Args:
        data: The pose mapping.
        path: Its path in the input, for error messages (e.g. ``scene.objects.table.pose``).
        default_frame: The frame when ``frame`` is not given.
        file: The input file, for error messages.

    Raises:
        ConfigError: A malformed pose, naming ``path``.
    """
    errors = _Errors(file)
    result = _read_pose(data, path, default_frame, errors, allow_frame=True)
    errors.raise_if_any()
    assert result is not None
    return result


def _read_pose(
    data: Any, path: str, default_frame: str, errors: _Errors, *, allow_frame: bool
) -> tuple[str, pin.SE3] | None:
    pose = _mapping(data, path, errors, "a pose {frame, xyz, quat} or {frame, xyz, rpy}")
    if pose is None:
        return None
    before = len(errors.found)
    _unknown_keys(pose, _POSE_KEYS if allow_frame else _POSE_KEYS - {"frame"}, path, errors)
    frame = pose.get("frame", default_frame)
    if not isinstance(frame, str) or not frame:
        errors.add(f"{path}.frame", f"expected a frame name, got {frame!r}")
    xyz = _number_list(pose.get("xyz", [0.0, 0.0, 0.0]), 3, "[x, y, z] in m", f"{path}.xyz", errors)
    rotation = _rotation(pose, path, errors)
    if len(errors.found) > before:
        return None
    return str(frame), pin.SE3(np.asarray(rotation, dtype=float), np.asarray(xyz, dtype=float))


def _read_shape(
    data: Mapping[str, Any], path: str, errors: _Errors, base_dir: Path
) -> Shape | None:
    given = [key for key in SHAPE_KEYS if key in data]
    if not given:
        errors.add(path, "an object needs a shape: one of box, cylinder, sphere, mesh")
        return None
    if len(given) > 1:
        errors.add(f"{path}.{given[1]}", f"an object has one shape, got {' and '.join(given)}")
        return None
    kind = given[0]
    where = f"{path}.{kind}"
    value = data[kind]
    if "scale" in data and (kind != "mesh" or isinstance(value, Mapping)):
        errors.add(f"{path}.scale", "'scale' belongs to a mesh given as {mesh: FILE, scale: [...]}")
        return None
    try:
        if kind == "box":
            size = _number_list(value, 3, "a box size [x, y, z] in m", where, errors)
            return Box((size[0], size[1], size[2])) if size else None
        if kind == "mesh":
            return _read_mesh(data, value, where, errors, base_dir)
        keys = {"radius", "height"} if kind == "cylinder" else {"radius"}
        spec = _mapping(value, where, errors, f"a {kind} {{{', '.join(sorted(keys))}}}")
        if spec is None:
            return None
        _unknown_keys(spec, keys, where, errors)
        missing = sorted(keys - set(spec))
        if missing:
            errors.add(where, f"a {kind} needs {' and '.join(missing)}")
            return None
        numbers = {k: _number(spec[k], "a length in m", f"{where}.{k}", errors) for k in keys}
        if any(v is None for v in numbers.values()):
            return None
        if kind == "cylinder":
            return Cylinder(numbers["radius"] or 0.0, numbers["height"] or 0.0)
        return Sphere(numbers["radius"] or 0.0)
    except SceneError as exc:
        errors.add(where, str(exc))
        return None


def _read_mesh(
    data: Mapping[str, Any], value: Any, where: str, errors: _Errors, base_dir: Path
) -> Mesh | None:
    scale: Any = [1.0, 1.0, 1.0]
    if isinstance(value, Mapping):
        _unknown_keys(value, {"file", "scale"}, where, errors)
        file, scale = value.get("file"), value.get("scale", scale)
        scale_path = f"{where}.scale"
    else:
        file, scale = value, data.get("scale", scale)
        scale_path = where.rsplit(".", 1)[0] + ".scale"
    if not isinstance(file, str) or not file:
        errors.add(where, f"expected a mesh file path or {{file, scale}}, got {file!r}")
        return None
    factors = _number_list(scale, 3, "scale factors [x, y, z]", scale_path, errors)
    if not factors:
        return None
    resolved = Path(file).expanduser()
    if not resolved.is_absolute():
        resolved = base_dir / resolved
    return Mesh(str(resolved), (factors[0], factors[1], factors[2]))


def _read_object(
    name: str, data: Any, path: str, errors: _Errors, base_dir: Path, allowed_keys: set[str]
) -> tuple[str, CollisionObject] | None:
    """An object with its pose relative to the returned frame (not yet resolved)."""
    entry = _mapping(data, path, errors, "an object {box|cylinder|sphere|mesh, pose}")
    if entry is None:
        return None
    _unknown_keys(entry, allowed_keys, path, errors)
    if not isinstance(name, str) or not name or "/" in name:
        errors.add(path, f"object name must be a non-empty string without '/', got {name!r}")
        return None
    shape = _read_shape(entry, path, errors, base_dir)
    default_frame = entry.get("link", WORLD_FRAME)
    pose = _read_pose(
        entry.get("pose", {}), f"{path}.pose", str(default_frame), errors, allow_frame=True
    )
    subframes: dict[str, pin.SE3] = {}
    raw_subframes = _mapping(entry.get("subframes", {}), f"{path}.subframes", errors, "subframes")
    for sub, sub_data in (raw_subframes or {}).items():
        read = _read_pose(sub_data, f"{path}.subframes.{sub}", name, errors, allow_frame=False)
        if read is not None:
            subframes[str(sub)] = read[1]
    if shape is None or pose is None or raw_subframes is None:
        return None
    try:
        return pose[0], CollisionObject(name, shape, pose[1], subframes)
    except SceneError as exc:
        errors.add(path, str(exc))
        return None


def object_from_dict(
    scene: PlanningScene,
    name: str,
    data: Any,
    path: str = "object",
    *,
    base_dir: str | Path = ".",
    file: str = "",
) -> CollisionObject:
    """Read one object and express its pose in the world frame of ``scene``.

    The pose's frame is resolved at the scene's joint state.

    Raises:
        ConfigError: A malformed entry or an unknown frame, naming ``path``.
    """
    errors = _Errors(file)
    read = _read_object(name, data, path, errors, Path(base_dir), _OBJECT_KEYS)
    errors.raise_if_any()
    assert read is not None
    frame, obj = read
    try:
        return obj.with_pose(scene.frame_pose(frame) * obj.pose)
    except SceneError as exc:
        raise ConfigError([Diagnostic(file, 0, 0, f"{path}.pose.frame", str(exc))]) from None


def _frame_base(frame: str) -> str:
    return frame.partition("/")[0]


def _place_objects(
    scene: PlanningScene,
    pending: dict[str, tuple[str, CollisionObject, str]],
    errors: _Errors,
) -> PlanningScene:
    """Add world objects whose frames may name other objects, in dependency order."""
    while pending:
        ready = [
            n
            for n, (frame, _, _) in pending.items()
            if _frame_base(frame) not in pending or _frame_base(frame) == n
        ]
        if not ready:
            for name, (frame, _, path) in sorted(pending.items()):
                errors.add(f"{path}.pose.frame", f"frame '{frame}' of '{name}' depends on itself")
            break
        for name in ready:
            frame, obj, path = pending.pop(name)
            if _frame_base(frame) == name:
                errors.add(
                    f"{path}.pose.frame", f"object '{name}' cannot be placed in its own frame"
                )
                continue
            try:
                world = scene.frame_pose(frame) * obj.pose
            except SceneError as exc:
                errors.add(f"{path}.pose.frame", str(exc))
                continue
            try:
                scene = scene.with_object(obj.with_pose(world))
            except SceneError as exc:
                errors.add(path, str(exc))
    return scene


def _pairs(value: Any, path: str, errors: _Errors) -> list[tuple[str, str]]:
    if not isinstance(value, list | tuple):
        errors.add(path, f"expected a list of name pairs [[a, b], ...], got {type(value).__name__}")
        return []
    pairs: list[tuple[str, str]] = []
    for i, pair in enumerate(value):
        ok = isinstance(pair, list | tuple) and len(pair) == 2
        if not ok or not all(isinstance(n, str) and n for n in pair):
            errors.add(f"{path}[{i}]", f"expected a pair of names [a, b], got {pair!r}")
            continue
        pairs.append((pair[0], pair[1]))
    return pairs


def apply_collision_pairs(
    scene: PlanningScene, pairs: Iterable[tuple[str, str]], allowed: bool
) -> PlanningScene:
    """Allow (or forbid) each pair; ``"*"`` in a pair means everything.

    Raises:
        SceneError: A name is neither a robot link nor an object of ``scene``.
    """
    for a, b in pairs:
        if a == ANY and b == ANY:
            names = [*scene.links, *scene.object_names()]
            scene = scene.allow_all(names) if allowed else scene.forbid_all(names)
        elif ANY in (a, b):
            name = b if a == ANY else a
            scene = scene.allow_all(name) if allowed else scene.forbid_all(name)
        else:
            scene = scene.allow(a, b) if allowed else scene.forbid(a, b)
    return scene


def _apply_pairs(
    scene: PlanningScene, pairs: list[tuple[str, str]], allowed: bool, path: str, errors: _Errors
) -> PlanningScene:
    # Wildcards first: they drop explicit entries, which the pairs then set.
    ordered = sorted(enumerate(pairs), key=lambda item: ANY not in item[1])
    for i, pair in ordered:
        try:
            scene = apply_collision_pairs(scene, [pair], allowed)
        except SceneError as exc:
            errors.add(f"{path}[{i}]", str(exc))
    return scene


def scene_from_dict(
    robot: RobotLike,
    data: Any,
    q: Iterable[float] | None = None,
    *,
    path: str = "scene",
    base_dir: str | Path = ".",
    file: str = "",
) -> PlanningScene:
    """Build a scene from its plain-data form (see the module docstring).

    Args:
        robot: The robot.
        data: The scene mapping (``objects``, ``attached``, ``allowed_collisions``,
            ``forbidden_collisions``; all optional).
        q: The joint state, at which frames are resolved; the robot's neutral
            state when omitted.
        path: Where ``data`` sits in its file, prefixed to error paths.
        base_dir: The directory relative mesh paths are resolved against.
        file: The file ``data`` came from, for error messages.

    Raises:
        ConfigError: Every malformed entry, unknown key, name or frame found,
            each naming its path (``scene.objects.table.pose.quat``).
    """
    errors = _Errors(file)
    try:
        scene = PlanningScene(robot, q)
    except SceneError as exc:
        raise ConfigError([Diagnostic(file, 0, 0, "", str(exc))]) from None
    root = _mapping(data, path, errors, "a scene {objects, attached, allowed_collisions}")
    if root is None:
        errors.raise_if_any()
        return scene
    _unknown_keys(root, set(_SCENE_KEYS), path, errors)
    folder = Path(base_dir)
    pending: dict[str, tuple[str, CollisionObject, str]] = {}
    objects = _mapping(root.get("objects", {}), f"{path}.objects", errors, "objects by name")
    for name, entry in (objects or {}).items():
        where = f"{path}.objects.{name}"
        read = _read_object(name, entry, where, errors, folder, _OBJECT_KEYS)
        if read is not None:
            pending[name] = (read[0], read[1], where)
    scene = _place_objects(scene, pending, errors)
    attached = _mapping(root.get("attached", {}), f"{path}.attached", errors, "attached objects")
    for name, entry in (attached or {}).items():
        scene = _attach_entry(scene, name, entry, f"{path}.attached.{name}", errors, folder)
    for key, allowed in (("allowed_collisions", True), ("forbidden_collisions", False)):
        if key in root:
            pairs = _pairs(root[key], f"{path}.{key}", errors)
            scene = _apply_pairs(scene, pairs, allowed, f"{path}.{key}", errors)
    errors.raise_if_any()
    return scene


def _attach_entry(
    scene: PlanningScene, name: str, entry: Any, where: str, errors: _Errors, base_dir: Path
) -> PlanningScene:
    if not isinstance(entry, Mapping) or not isinstance(entry.get("link"), str):
        errors.add(f"{where}.link", "an attached object needs 'link': the robot link holding it")
        return scene
    read = _read_object(name, entry, where, errors, base_dir, _ATTACHED_KEYS)
    touch = entry.get("touch_links", [])
    if not isinstance(touch, list) or not all(isinstance(t, str) for t in touch):
        errors.add(f"{where}.touch_links", f"expected a list of link names, got {touch!r}")
        return scene
    if read is None:
        return scene
    frame, obj = read
    link = entry["link"]
    try:
        if frame == link:  # the written form: exact, no round trip through the world frame
            return scene.with_attached(AttachedObject(obj, link, frozenset(touch)))
        world = scene.frame_pose(frame) * obj.pose
    except SceneError as exc:
        errors.add(f"{where}.pose.frame", str(exc))
        return scene
    try:
        return scene.with_object(obj.with_pose(world)).attach(name, link, touch)
    except SceneError as exc:
        errors.add(where, str(exc))
        return scene
