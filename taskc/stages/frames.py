"""Poses relative to named frames, and the frame a motion stage moves (its IK frame)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
import pinocchio as pin

WORLD = "world"


class FrameResolver(Protocol):
    """What resolving a frame needs of a scene (``PlanningScene`` provides it)."""

    def frame_pose(
        self, name: str, q: np.ndarray | None = None, relative_to: str | None = None
    ) -> pin.SE3:
        """World pose of a link, tool frame, object or ``object/subframe``."""
        ...

    def has_frame(self, name: str) -> bool:
        """Whether ``name`` is a frame of the scene."""
        ...


def transform(
    xyz: Sequence[float] = (0.0, 0.0, 0.0),
    rpy: Sequence[float] | None = None,
    quat: Sequence[float] | None = None,
) -> pin.SE3:
    """A rigid transform from a translation and an rpy (URDF convention) or xyzw quaternion."""
    if quat is not None:
        x, y, z, w = (float(v) for v in quat)
        rotation = pin.Quaternion(w, x, y, z).normalized().matrix()
    elif rpy is not None:
        rotation = pin.rpy.rpyToMatrix(*(float(v) for v in rpy))
    else:
        rotation = np.eye(3)
    return pin.SE3(rotation, np.asarray(xyz, dtype=float))


@dataclass(frozen=True)
class FramePose:
    """A pose given relative to a named frame (MTC's ``PoseStamped``).

    Attributes:
        frame: ``world``, a robot link or tool frame, a scene object or ``object/subframe``.
        offset: The pose in that frame.
    """

    frame: str = WORLD
    offset: pin.SE3 = field(default_factory=pin.SE3.Identity)

    def resolve(self, scene: FrameResolver) -> pin.SE3:
        """The pose in world coordinates, for the frames of ``scene``.

        Raises:
            taskc.scene.SceneError: The frame is not known in the scene.
        """
        if self.frame == WORLD:
            return pin.SE3(self.offset)
        return scene.frame_pose(self.frame) * self.offset


@dataclass(frozen=True)
class IKFrame:
    """The frame a stage moves to a target: a robot link (or attached object) plus an offset.

    Attributes:
        link: A robot link, tool frame, or attached object (or its subframe).
        offset: The frame's pose relative to ``link``.
    """

    link: str
    offset: pin.SE3 = field(default_factory=pin.SE3.Identity)
