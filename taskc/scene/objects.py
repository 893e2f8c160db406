"""Scene objects: a named shape at a pose with subframes, and its attached form."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np
import pinocchio as pin

from taskc.scene.errors import SceneError
from taskc.scene.shapes import Box, Cylinder, Mesh, Shape, Sphere

POSE_TOLERANCE = 1e-4
"""Largest element-wise difference of two pose matrices that still counts as the same pose."""


def same_pose(a: pin.SE3, b: pin.SE3, tolerance: float = POSE_TOLERANCE) -> bool:
    """Whether two poses agree within ``tolerance`` (MTC: matrix difference ``isZero(1e-4)``)."""
    return bool(np.max(np.abs(a.homogeneous - b.homogeneous)) <= tolerance)


def _exact_pose(a: pin.SE3, b: pin.SE3) -> bool:
    return bool(np.array_equal(a.homogeneous, b.homogeneous))


def _check_name(kind: str, name: str) -> None:
    if not isinstance(name, str) or not name or "/" in name:
        raise SceneError(f"{kind} name must be a non-empty string without '/', got {name!r}")


@dataclass(frozen=True, eq=False)
class CollisionObject:
    """A named collision shape at a pose, with optional named subframes.

    The pose is in the world frame for a world object, and in the link frame
    for the object held by an :class:`AttachedObject`. Subframes are poses in
    the object's own frame and are addressed as ``"object/subframe"``.

    Poses are copied on construction; treat them as read-only.

    Attributes:
        name: Unique name in the scene; must not be a robot link name.
        shape: The collision shape.
        pose: Pose of the shape's frame.
        subframes: Named poses relative to the object's frame.
    """

    name: str
    shape: Shape
    pose: pin.SE3 = field(default_factory=pin.SE3.Identity)
    subframes: Mapping[str, pin.SE3] = field(default_factory=dict)

    def __post_init__(self) -> None:
        _check_name("object", self.name)
        if not isinstance(self.shape, Box | Cylinder | Sphere | Mesh):
            raise SceneError(
                f"object '{self.name}': shape must be a Box, Cylinder, Sphere or Mesh, "
                f"got {type(self.shape).__name__}"
            )
        if not isinstance(self.pose, pin.SE3):
            raise SceneError(f"object '{self.name}': pose must be a pinocchio.SE3")
        subframes: dict[str, pin.SE3] = {}
        for sub, pose in self.subframes.items():
            _check_name(f"object '{self.name}': subframe", sub)
            if not isinstance(pose, pin.SE3):
                raise SceneError(f"object '{self.name}': subframe '{sub}' must be a pinocchio.SE3")
            subframes[sub] = pin.SE3(pose)
        object.__setattr__(self, "pose", pin.SE3(self.pose))
        object.__setattr__(self, "subframes", MappingProxyType(subframes))

    def with_pose(self, pose: pin.SE3) -> CollisionObject:
        """The same object at another pose."""
        return CollisionObject(self.name, self.shape, pose, self.subframes)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, CollisionObject):
            return NotImplemented
        return (
            self.name == other.name
            and self.shape == other.shape
            and _exact_pose(self.pose, other.pose)
            and self.subframes.keys() == other.subframes.keys()
            and all(_exact_pose(p, other.subframes[k]) for k, p in self.subframes.items())
        )

    def __hash__(self) -> int:
        return hash((self.name, self.shape))

    def matches(self, other: CollisionObject, tolerance: float = POSE_TOLERANCE) -> bool:
        """Same name and shape, and the same pose within ``tolerance`` (MTC compatibility)."""
        return (
            self.name == other.name
            and self.shape == other.shape
            and same_pose(self.pose, other.pose, tolerance)
        )


@dataclass(frozen=True)
class AttachedObject:
    """An object held by a robot link: it moves with the link.

    Collisions between the object and its ``touch_links`` are ignored; the
    link it is attached to always counts as a touch link. It still collides
    with every other link and with world objects.

    Attributes:
        object: The object, its pose relative to ``link``.
        link: The robot link holding it.
        touch_links: Links allowed to touch it (``link`` included).
    """

    object: CollisionObject
    link: str
    touch_links: frozenset[str] = frozenset()

    def __post_init__(self) -> None:
        touch = frozenset(self.touch_links) | {self.link}
        object.__setattr__(self, "touch_links", touch)

    @property
    def name(self) -> str:
        """The attached object's name."""
        return self.object.name

    def matches(self, other: AttachedObject, tolerance: float = POSE_TOLERANCE) -> bool:
        """Same object (pose in the link frame within ``tolerance``) on the same link."""
        return self.link == other.link and self.object.matches(other.object, tolerance)
