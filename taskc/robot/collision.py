"""The robot's collision geometry with its self-collision pairs."""

from __future__ import annotations

from pathlib import Path

import pinocchio as pin


def build_collision_model(
    model: pin.Model,
    urdf_path: Path,
    package_dirs: list[str],
    disabled: frozenset[frozenset[str]],
) -> pin.GeometryModel:
    """Collision geometry of the URDF, with a pair for every two objects that can collide.

    Pairs are skipped when both objects move with the same joint (they never move
    relative to each other) or when their links are a disabled pair.
    """
    geom = pin.buildGeomFromUrdf(
        model, str(urdf_path), pin.GeometryType.COLLISION, package_dirs=package_dirs
    )
    link_of = [model.frames[g.parentFrame].name for g in geom.geometryObjects]
    joint_of = [g.parentJoint for g in geom.geometryObjects]
    for first in range(len(link_of)):
        for second in range(first + 1, len(link_of)):
            same_body = joint_of[first] == joint_of[second]
            if same_body or frozenset((link_of[first], link_of[second])) in disabled:
                continue
            geom.addCollisionPair(pin.CollisionPair(first, second))
    return geom
