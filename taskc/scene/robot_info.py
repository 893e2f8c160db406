"""What the scene derives once per robot: link and frame names, the default ACM."""

from __future__ import annotations

import weakref
from typing import Any

import pinocchio as pin

from taskc.scene.acm import AllowedCollisionMatrix
from taskc.scene.world import RobotLike, WorldCache

WORLD_FRAME = "world"
"""The name of the fixed world frame (pinocchio's ``universe``)."""


class RobotInfo:
    """Names and defaults of one robot, shared by all of its scenes.

    Attributes:
        robot: The robot.
        links: Names of the robot's links (URDF links, pinocchio BODY frames).
        frame_ids: Frame id of every link and tool frame (BODY and OP frames).
        default_acm: The SRDF-disabled link pairs, allowed.
        worlds: The robot's cache of collision worlds.
    """

    def __init__(self, robot: RobotLike) -> None:
        """Read names from ``robot.model``."""
        self.robot = robot
        model = robot.model
        kinds = (pin.FrameType.BODY, pin.FrameType.OP_FRAME)
        self.frame_ids: dict[str, int] = {}
        for fid, frame in enumerate(model.frames):
            if frame.type in kinds and frame.name not in self.frame_ids:
                self.frame_ids[frame.name] = fid
        self.frame_ids.pop("universe", None)
        self.links: frozenset[str] = frozenset(
            f.name for f in model.frames if f.type == pin.FrameType.BODY
        )
        pairs = [sorted(pair) for pair in robot.disabled_collisions if len(pair) == 2]
        self.default_acm = AllowedCollisionMatrix((a, b) for a, b in pairs)
        self.worlds = WorldCache(robot)
        self.nq: int = int(model.nq)


_INFO: weakref.WeakKeyDictionary[Any, RobotInfo] = weakref.WeakKeyDictionary()
_PINNED: dict[int, RobotInfo] = {}


def robot_info(robot: RobotLike) -> RobotInfo:
    """The shared :class:`RobotInfo` of ``robot``, built on first use."""
    try:
        info = _INFO.get(robot)
        if info is None:
            info = _INFO[robot] = RobotInfo(robot)
        return info
    except TypeError:  # not weak-referenceable or not hashable: keep it alive
        info = _PINNED.get(id(robot))
        if info is None or info.robot is not robot:
            info = _PINNED[id(robot)] = RobotInfo(robot)
        return info
