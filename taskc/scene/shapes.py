"""Collision shapes of scene objects: box, cylinder, sphere and mesh."""

from __future__ import annotations

import functools
import os
from dataclasses import dataclass
from typing import Any

import coal
import numpy as np

from taskc.scene.errors import SceneError


def _positive(kind: str, **values: float) -> None:
    for name, value in values.items():
        if not np.isfinite(value) or value <= 0.0:
            raise SceneError(f"{kind} {name} must be a positive number of metres, got {value!r}")


@dataclass(frozen=True)
class Box:
    """An axis-aligned box centred on its pose.

    Attributes:
        size: Edge lengths along x, y, z in metres.
    """

    size: tuple[float, float, float]

    def __post_init__(self) -> None:
        size = tuple(float(v) for v in self.size)
        if len(size) != 3:
            raise SceneError(f"box size needs 3 values [x, y, z], got {len(size)}")
        _positive("box", x=size[0], y=size[1], z=size[2])
        object.__setattr__(self, "size", size)


@dataclass(frozen=True)
class Cylinder:
    """A cylinder along the z axis of its pose, centred on it.

    Attributes:
        radius: Radius in metres.
        height: Length along z in metres.
    """

    radius: float
    height: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "radius", float(self.radius))
        object.__setattr__(self, "height", float(self.height))
        _positive("cylinder", radius=self.radius, height=self.height)


@dataclass(frozen=True)
class Sphere:
    """A sphere centred on its pose.

    Attributes:
        radius: Radius in metres.
    """

    radius: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "radius", float(self.radius))
        _positive("sphere", radius=self.radius)


@dataclass(frozen=True)
class Mesh:
    """A triangle mesh loaded from a file (STL, OBJ, DAE, ... via assimp).

    Attributes:
        path: The mesh file; stored as an absolute path.
        scale: Scale factors along x, y, z applied to the vertices.
    """

    path: str
    scale: tuple[float, float, float] = (1.0, 1.0, 1.0)

    def __post_init__(self) -> None:
        path = os.path.abspath(os.fspath(self.path))
        if not os.path.isfile(path):
            raise SceneError(f"mesh file not found: '{self.path}' (resolved to '{path}')")
        scale = tuple(float(v) for v in self.scale)
        if len(scale) != 3:
            raise SceneError(f"mesh scale needs 3 values [x, y, z], got {len(scale)}")
        _positive("mesh", scale_x=scale[0], scale_y=scale[1], scale_z=scale[2])
        object.__setattr__(self, "path", path)
        object.__setattr__(self, "scale", scale)


Shape = Box | Cylinder | Sphere | Mesh
"""Any collision shape a scene object can have."""


@functools.lru_cache(maxsize=256)
def coal_geometry(shape: Shape) -> Any:
    """The coal collision geometry of ``shape``, built once and shared.

    Every collision world that holds an equal shape uses the same coal object,
    so a mesh file is read only once per process.

    Raises:
        SceneError: The mesh file cannot be read.
    """
    if isinstance(shape, Box):
        return coal.Box(*shape.size)
    if isinstance(shape, Cylinder):
        return coal.Cylinder(shape.radius, shape.height)
    if isinstance(shape, Sphere):
        return coal.Sphere(shape.radius)
    try:
        return coal.MeshLoader().load(shape.path, np.asarray(shape.scale, dtype=float))
    except ValueError as exc:
        raise SceneError(f"cannot read mesh file '{shape.path}': assimp cannot load it") from exc
