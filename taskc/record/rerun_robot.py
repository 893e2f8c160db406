"""The robot in a rerun recording: URDF meshes once, joint transforms per timeline.

Imported only by the recorder: it imports rerun at the top.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import rerun as rr
from numpy.typing import NDArray
from rerun.urdf import UrdfJoint, UrdfTree

if TYPE_CHECKING:
    from taskc.robot.model import RobotModel

FloatArray = NDArray[np.float64]

ROBOT_ENTITY = "robot"
"""Entity prefix of the robot's geometry (``/robot/visual_geometries/<link>/...``)."""
JOINTS_ENTITY = "robot_state"
"""Entity prefix of the joint transforms (``/robot_state/<joint>``), one per movable joint."""
WORLD_FRAME = "world"
"""The named frame every scene object and marker is placed in; parent of the robot's root."""

_MOVABLE = frozenset({"revolute", "continuous", "prismatic"})


@contextmanager
def package_paths(dirs: list[str]) -> Iterator[None]:
    """Let rerun's URDF importer resolve ``package://`` URIs below ``dirs``.

    Without ``ROS_PACKAGE_PATH`` or ``AMENT_PREFIX_PATH`` the importer only warns
    and silently records no meshes. ``dirs`` are put in front of both (a
    ``share`` directory's parent is an ament prefix) and both are restored after.
    """
    saved = {key: os.environ.get(key) for key in ("ROS_PACKAGE_PATH", "AMENT_PREFIX_PATH")}
    shares = [d.rstrip("/") for d in dirs]
    prefixes = [os.path.dirname(d) for d in shares if os.path.basename(d) == "share"]
    for key, values in (("ROS_PACKAGE_PATH", shares), ("AMENT_PREFIX_PATH", prefixes)):
        kept = saved[key]
        if values:
            os.environ[key] = os.pathsep.join([*values, *([kept] if kept else [])])
    try:
        yield
    finally:
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value


@dataclass(frozen=True)
class JointSource:
    """Where a URDF joint's value comes from in the robot's state vector.

    Attributes:
        joint: rerun's URDF joint (computes the transform).
        index: Column of ``q`` (the primary's column for a mimic joint), or None.
        multiplier: Mimic multiplier (1 for an active joint).
        offset: Mimic offset (0 for an active joint).
    """

    joint: UrdfJoint
    index: int | None
    multiplier: float = 1.0
    offset: float = 0.0

    def values(self, states: FloatArray) -> FloatArray:
        """This joint's value in each row of ``states``."""
        if self.index is None:
            return np.zeros(len(states))
        return self.multiplier * states[:, self.index] + self.offset

    def transforms(self, states: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Child-in-parent translations ``(N, 3)`` and xyzw quaternions ``(N, 4)``.

        URDF semantics: the joint origin, then a rotation about (revolute) or a
        translation along (prismatic) the joint axis, in the origin's frame.
        """
        values = self.values(states)
        n = len(values)
        origin = rpy_quaternion(self.joint.origin_rpy)
        xyz = np.asarray(self.joint.origin_xyz, dtype=float)
        axis = np.asarray(self.joint.axis, dtype=float)
        axis = axis / (np.linalg.norm(axis) or 1.0)
        if self.joint.joint_type == "prismatic":
            moved = rotate(origin, axis)
            translations = xyz[None, :] + values[:, None] * moved[None, :]
            return translations, np.repeat(origin[None, :], n, axis=0)
        half = values / 2.0
        about = np.column_stack([axis[None, :] * np.sin(half)[:, None], np.cos(half)])
        return np.repeat(xyz[None, :], n, axis=0), quaternion_product(origin, about)


def rpy_quaternion(rpy: tuple[float, float, float]) -> FloatArray:
    """The xyzw quaternion of URDF roll-pitch-yaw (``Rz(y) Ry(p) Rx(r)``)."""
    r, p, y = (float(v) / 2.0 for v in rpy)
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return np.array(
        [
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy,
        ]
    )


def quaternion_product(a: FloatArray, b: FloatArray) -> FloatArray:
    """``a ⊗ b`` for xyzw quaternions; ``a`` of shape ``(4,)``, ``b`` of shape ``(N, 4)``."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b[:, 0], b[:, 1], b[:, 2], b[:, 3]
    return np.column_stack(
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ]
    )


def rotate(q: FloatArray, v: FloatArray) -> FloatArray:
    """Vector ``v`` rotated by the xyzw quaternion ``q``."""
    u, w = q[:3], q[3]
    return np.asarray(v + 2.0 * np.cross(u, np.cross(u, v) + w * v), dtype=float)


class RobotTrack:
    """Logs the robot's geometry and then its states on any timeline.

    Args:
        rec: The recording.
        robot: The robot; its URDF is imported with meshes resolved.
    """

    def __init__(self, rec: rr.RecordingStream, robot: RobotModel) -> None:
        self.rec = rec
        self.robot = robot
        with package_paths(list(robot.package_dirs)):
            self.tree = UrdfTree.from_file_path(str(robot.urdf_path), ROBOT_ENTITY)
            self.tree.log_to_recording(rec)
        root = self.tree.root_link().name
        rec.log(
            "world_frame",
            rr.Transform3D(parent_frame=WORLD_FRAME, child_frame=root),
            static=True,
        )
        self.sources = self._sources()

    def _sources(self) -> list[JointSource]:
        names = list(self.robot.joint_names)
        mimics = self.robot.mimic_joints
        sources = []
        for joint in self.tree.joints():
            if joint.joint_type not in _MOVABLE:
                continue
            if joint.name in names:
                sources.append(JointSource(joint, names.index(joint.name)))
            elif joint.name in mimics and mimics[joint.name].primary in names:
                mimic = mimics[joint.name]
                index = names.index(mimic.primary)
                sources.append(JointSource(joint, index, mimic.multiplier, mimic.offset))
            else:
                sources.append(JointSource(joint, None))
        return sources

    def send_states(self, timeline: str, indices: list[int], states: FloatArray) -> None:
        """Pose the robot at ``states[i]`` at sequence ``indices[i]`` of ``timeline``.

        Args:
            timeline: A sequence timeline, e.g. ``solution_1``.
            indices: One sequence number per row.
            states: Full robot states, shape ``(len(indices), nq)``.
        """
        if not indices:
            return
        time = rr.TimeColumn(timeline, sequence=indices)
        for source in self.sources:
            translations, quaternions = source.transforms(states)
            n = len(indices)
            columns = rr.Transform3D.columns(
                translation=translations,
                quaternion=quaternions,
                parent_frame=[source.joint.parent_link] * n,
                child_frame=[source.joint.child_link] * n,
            )
            self.rec.send_columns(f"{JOINTS_ENTITY}/{source.joint.name}", [time], columns)
