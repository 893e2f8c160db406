"""The end effector drawn at an IK target: meshes once, one pose and tint per attempt.

MTC draws the end effector semi-transparent at every IK target, tinted red when
IK failed. Here its visual meshes are logged once below ``ik_ghost``, each with
its fixed placement in the mounting link as an entity-path transform; per
``attempt`` entry only the transform of ``ik_ghost`` (the mount's world pose,
shrunk to :data:`HIDDEN_SCALE` when the attempt has no IK target) and the tint
are sent. The meshes are logged on the ``attempt`` timeline (at its first
index), so the solution timelines do not show them. Every ghost entity is in
rerun's implicit entity-path frames, which the recorder joins to the world
frame (``rerun_blueprint.join_entity_frames``), so the 3D view always finds a
transform path to them. Imported only by the recorder.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin
import rerun as rr
from numpy.typing import NDArray

from taskc.record.rerun_markers import parse_pose

if TYPE_CHECKING:
    from taskc.robot.model import EndEffector, RobotModel

FloatArray = NDArray[np.float64]

GHOST_ENTITY = "ik_ghost"
"""The ghost's mounting link (the end effector's parent link); its meshes are below it."""
GHOST_TIMELINE = "attempt"
"""The timeline the ghost appears on."""
HIDDEN_SCALE = 1e-4
"""Scale of the ghost at attempts without an IK target: a 20 cm hand becomes 20 µm.

A zero scale would hide it completely but is an invalid transform for the viewer.
"""
FAILED_TINT = (255, 60, 60, 110)
REACHED_TINT = (80, 200, 255, 90)

_MEDIA = {".dae": "model/vnd.collada+xml", ".stl": "model/stl", ".obj": "model/obj"}
_MEDIA.update({".glb": "model/gltf-binary", ".gltf": "model/gltf+json"})


def _xyzquat(pose: pin.SE3) -> list[float]:
    return [float(v) for v in pin.SE3ToXYZQUAT(pose)]


def _se3(value: Any) -> pin.SE3 | None:
    parsed = parse_pose(value)
    if parsed is None:
        return None
    xyz, rotation = parsed
    return pin.SE3(rotation, xyz)


@dataclass(frozen=True)
class VisualMesh:
    """A ``<visual>`` mesh of the URDF: its link, its pose in the link, its file."""

    link: str
    origin: pin.SE3
    path: Path


def _resolve(filename: str, robot: RobotModel) -> Path | None:
    if filename.startswith("package://"):
        relative = filename.removeprefix("package://")
        for folder in robot.package_dirs:
            candidate = Path(folder) / relative
            if candidate.is_file():
                return candidate
        return None
    path = Path(filename.removeprefix("file://"))
    if not path.is_absolute():
        path = Path(robot.urdf_path).parent / path
    return path if path.is_file() else None


def _triple(element: ET.Element | None, key: str) -> list[float]:
    text = element.get(key) if element is not None else None
    return [float(v) for v in (text or "0 0 0").split()]


def urdf_visuals(robot: RobotModel) -> list[VisualMesh]:
    """The URDF's visual meshes in a format the viewer reads, unscaled ones only.

    Read from the XML directly: building pinocchio's visual model would load
    every mesh (half a second for the Panda) just to learn their paths.
    """
    found: list[VisualMesh] = []
    root = ET.parse(robot.urdf_path).getroot()
    for link in root.iter("link"):
        for visual in link.iter("visual"):
            mesh = visual.find("geometry/mesh")
            if mesh is None or not mesh.get("filename"):
                continue
            scale = [float(v) for v in (mesh.get("scale") or "1 1 1").split()]
            path = _resolve(str(mesh.get("filename")), robot)
            if path is None or path.suffix.lower() not in _MEDIA or not np.allclose(scale, 1.0):
                continue
            origin = visual.find("origin")
            xyz, rpy = _triple(origin, "xyz"), _triple(origin, "rpy")
            placement = pin.SE3(pin.rpy.rpyToMatrix(*rpy), np.asarray(xyz, dtype=float))
            found.append(VisualMesh(str(link.get("name")), placement, path))
    return found


class EefGhost:
    """An end effector's meshes, posed at IK targets on the ``attempt`` timeline.

    Args:
        rec: The recording.
        robot: The robot.
        q: The state whose finger positions the ghost shows.
        eef: The end effector (default: the robot's first).
    """

    def __init__(
        self, rec: rr.RecordingStream, robot: RobotModel, q: FloatArray, eef: EndEffector | None
    ) -> None:
        self.rec = rec
        self.robot = robot
        self.q = q
        self.eef = eef
        self.meshes: list[str] = []
        if eef is not None:
            self._log_meshes(eef)

    @classmethod
    def for_robot(cls, rec: rr.RecordingStream, robot: RobotModel, q: FloatArray) -> EefGhost:
        """The ghost of the robot's first end effector (drawing nothing if it has none)."""
        eef = next(iter(robot.end_effectors.values()), None)
        return cls(rec, robot, q, eef)

    def _log_meshes(self, eef: EndEffector) -> None:
        mount = self.robot.fk(self.q, eef.parent_link)
        links = set(eef.links) | {eef.parent_link}
        visuals = [v for v in urdf_visuals(self.robot) if v.link in links]
        first = [rr.TimeColumn(GHOST_TIMELINE, sequence=[0])]
        for i, visual in enumerate(visuals):
            placement = mount.actInv(self.robot.fk(self.q, visual.link)) * visual.origin
            xyzquat = _xyzquat(placement)
            entity = f"{GHOST_ENTITY}/{rr.escape_entity_path_part(f'{visual.link}_{i}')}"
            self.rec.log(
                entity,
                rr.Transform3D(translation=xyzquat[:3], quaternion=rr.Quaternion(xyzw=xyzquat[3:])),
                static=True,
            )
            media = _MEDIA[visual.path.suffix.lower()]
            self.rec.send_columns(
                entity,
                first,
                rr.Asset3D.columns(blob=[visual.path.read_bytes()], media_type=[media]),
            )
            self.meshes.append(entity)

    def mount_pose(
        self, data: Mapping[str, Any], reached: FloatArray | None = None
    ) -> pin.SE3 | None:
        """World pose of the ghost's mounting link for an IK-target marker, or None.

        The marker's ``pose`` is the target of its IK frame: ``ik_frame`` (or
        ``link``) names the frame's link, ``offset`` its pose in that link; by
        default the IK frame is the end effector's parent link. Without an
        ``offset`` the pose is taken as the link's own.

        Args:
            data: The marker's payload.
            reached: The robot state IK reached, if it succeeded: the mount is
                then where the state puts it.
        """
        if self.eef is None:
            return None
        if reached is not None:
            return self.robot.fk(reached, self.eef.parent_link)
        target = _se3(data.get("pose", data))
        if target is None:
            return None
        ik = data.get("ik_frame")
        link = data.get("link", ik.get("link") if isinstance(ik, Mapping) else ik)
        offset = _se3(data.get("offset", ik.get("offset") if isinstance(ik, Mapping) else None))
        frame_pose = target * offset.inverse() if offset is not None else target
        if isinstance(link, str) and link in self.robot.frames and link != self.eef.parent_link:
            mount = self.robot.fk(self.q, self.eef.parent_link)
            in_mount = mount.actInv(self.robot.fk(self.q, link))
            return frame_pose * in_mount.inverse()
        return frame_pose

    def send(self, indices: list[int], poses: list[pin.SE3 | None], failed: list[bool]) -> None:
        """Pose (or hide) the ghost at each ``attempt`` index; tint it by outcome."""
        if not self.meshes or not indices:
            return
        time = rr.TimeColumn(GHOST_TIMELINE, sequence=indices)
        rows = [_xyzquat(p) if p is not None else [0, 0, 0, 0, 0, 0, 1] for p in poses]
        table = np.asarray(rows, dtype=float)
        scale = np.array([1.0 if p is not None else HIDDEN_SCALE for p in poses])
        columns = rr.Transform3D.columns(
            translation=table[:, :3],
            quaternion=table[:, 3:],
            scale=np.repeat(scale[:, None], 3, axis=1),
        )
        self.rec.send_columns(GHOST_ENTITY, [time], columns)
        tints = [FAILED_TINT if f else REACHED_TINT for f in failed]
        for entity in self.meshes:
            self.rec.send_columns(entity, [time], rr.Asset3D.columns(albedo_factor=tints))
