"""Scene objects in a rerun recording: shapes once, poses per frame (attached ones follow links).

Imported only by the recorder: it imports rerun at the top.
"""

from __future__ import annotations

import zlib
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin
import rerun as rr
from numpy.typing import NDArray

from taskc.record.rerun_robot import WORLD_FRAME

if TYPE_CHECKING:
    from taskc.scene import PlanningScene

FloatArray = NDArray[np.float64]

OBJECTS_ENTITY = "scene/objects"
"""Entity prefix of the scene objects (``/scene/objects/<name>``)."""

_PALETTE = [(186, 160, 120), (90, 140, 200), (120, 180, 120), (200, 150, 80), (160, 120, 190)]


def object_frame(name: str) -> str:
    """The named frame of scene object ``name``."""
    return f"object/{name}"


def _color(name: str) -> tuple[int, int, int]:
    return _PALETTE[zlib.crc32(name.encode()) % len(_PALETTE)]


def shape_archetype(name: str, shape: Any, color: tuple[int, int, int]) -> Any:
    """The rerun archetype drawing ``shape`` centred on its frame, labelled ``name``."""
    from taskc.scene.shapes import Box, Cylinder, Mesh, Sphere

    if isinstance(shape, Box):
        half = [v / 2 for v in shape.size]
        return rr.Boxes3D(
            half_sizes=[half], colors=[color], labels=[name], fill_mode="solid", show_labels=True
        )
    if isinstance(shape, Cylinder):
        return rr.Cylinders3D(
            lengths=[shape.height],
            radii=[shape.radius],
            colors=[color],
            labels=[name],
            fill_mode="solid",
            show_labels=True,
        )
    if isinstance(shape, Sphere):
        r = shape.radius
        return rr.Ellipsoids3D(
            half_sizes=[[r, r, r]], colors=[color], labels=[name], fill_mode="solid"
        )
    if isinstance(shape, Mesh):
        return rr.Asset3D(path=shape.path, albedo_factor=color)
    return rr.Points3D([[0.0, 0.0, 0.0]], labels=[name], colors=[color])


@dataclass
class ObjectTrack:
    """The poses of one object over the frames of one timeline (``present`` False: absent)."""

    name: str
    shape: Any
    translations: list[Sequence[float] | FloatArray] = field(default_factory=list)
    quaternions: list[Sequence[float] | FloatArray] = field(default_factory=list)
    present: list[bool] = field(default_factory=list)


class SceneTrack:
    """Collects object poses frame by frame, then sends them as columns.

    Every object ever seen gets its shape logged once (static) in its own named
    frame; per frame only that frame's transform is sent. Objects absent from a
    frame's scene are scaled to zero there; attached objects follow their link.
    """

    def __init__(self, rec: rr.RecordingStream) -> None:
        self.rec = rec
        self.shapes: dict[str, Any] = {}
        self._cache: dict[int, tuple[PlanningScene, list[tuple[str, Any, FloatArray | None]]]] = {}

    def new_timeline(self) -> dict[str, ObjectTrack]:
        """An empty per-object collection for one timeline."""
        return {}

    def add_frame(
        self, tracks: dict[str, ObjectTrack], scene: PlanningScene | None, q: FloatArray
    ) -> None:
        """Record where every object of ``scene`` is with the robot at ``q``."""
        frame = len(next(iter(tracks.values())).present) if tracks else 0
        seen: set[str] = set()
        for name, shape, fixed in self._contents(scene):
            track = tracks.get(name)
            if track is None:
                track = tracks[name] = ObjectTrack(name, shape)
                for _ in range(frame):
                    _absent(track)
            assert scene is not None
            xyzquat = fixed if fixed is not None else _xyzquat(scene.frame_pose(name, q))
            track.translations.append(xyzquat[:3])
            track.quaternions.append(xyzquat[3:])
            track.present.append(True)
            seen.add(name)
        for name, track in tracks.items():
            if name not in seen:
                _absent(track)

    def _contents(self, scene: PlanningScene | None) -> list[tuple[str, Any, FloatArray | None]]:
        """``(name, shape, pose or None if attached)`` of a scene's objects, cached per scene."""
        if scene is None:
            return []
        cached = self._cache.get(id(scene))
        if cached is not None and cached[0] is scene:
            return cached[1]
        contents: list[tuple[str, Any, FloatArray | None]] = [
            (n, o.shape, _xyzquat(o.pose)) for n, o in scene.objects.items()
        ]
        contents += [(n, a.object.shape, None) for n, a in scene.attached.items()]
        for name, shape, _ in contents:
            self._ensure_shape(name, shape)
        self._cache[id(scene)] = (scene, contents)
        return contents

    def _ensure_shape(self, name: str, shape: Any) -> None:
        if name in self.shapes:
            return
        self.shapes[name] = shape
        entity = f"{OBJECTS_ENTITY}/{name}"
        self.rec.log(entity, shape_archetype(name, shape, _color(name)), static=True)
        self.rec.log(entity, rr.CoordinateFrame(object_frame(name)), static=True)

    def send(self, timeline: str, indices: list[int], tracks: dict[str, ObjectTrack]) -> None:
        """Send the collected poses at ``indices`` of sequence timeline ``timeline``."""
        if not indices:
            return
        time = rr.TimeColumn(timeline, sequence=indices)
        for name, track in tracks.items():
            scales = np.repeat(np.asarray(track.present, dtype=float)[:, None], 3, axis=1)
            columns = rr.Transform3D.columns(
                translation=np.asarray(track.translations, dtype=float),
                quaternion=np.asarray(track.quaternions, dtype=float),
                scale=scales,
                parent_frame=[WORLD_FRAME] * len(scales),
                child_frame=[object_frame(name)] * len(scales),
            )
            self.rec.send_columns(f"scene/poses/{name}", [time], columns)


def _absent(track: ObjectTrack) -> None:
    track.translations.append((0.0, 0.0, 0.0))
    track.quaternions.append((0.0, 0.0, 0.0, 1.0))
    track.present.append(False)


def _xyzquat(pose: pin.SE3) -> FloatArray:
    """``[x, y, z, qx, qy, qz, qw]`` of a pose."""
    return np.asarray(pin.SE3ToXYZQUAT(pose), dtype=float)
