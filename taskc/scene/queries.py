"""Collision and distance queries on a bound collision world."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import coal
import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from taskc.scene.world import Binding, CollisionWorld

FloatArray = NDArray[np.float64]
PairSet = Literal["all", "self", "world"]
"""Pairs a distance query covers: all, robot and attached only, or against world objects."""


@dataclass(frozen=True)
class Contact:
    """One contact between two bodies.

    Attributes:
        pair: The two names (links or objects), sorted.
        position: Contact point in the world frame (m).
        normal: Contact normal in the world frame, from the first body of the
            checked pair towards the second.
        depth: Penetration depth (m, positive).
    """

    pair: tuple[str, str]
    position: FloatArray
    normal: FloatArray
    depth: float


@dataclass(frozen=True)
class Clearance:
    """The closest pair of bodies and how far apart they are.

    Attributes:
        distance: Minimum distance (m); zero or negative when in collision,
            ``inf`` when no pair is checked.
        pair: The two names (links or objects), sorted; None when no pair is checked.
        points: The nearest points in the world frame, in the order of ``pair``.
    """

    distance: float
    pair: tuple[str, str] | None
    points: tuple[FloatArray, FloatArray] | None = None


def _names(world: CollisionWorld, k: int) -> tuple[tuple[str, str], bool]:
    i, j = world.pairs[k]
    a, b = world.owners[i], world.owners[j]
    return ((a, b), False) if a <= b else ((b, a), True)


def colliding(world: CollisionWorld, binding: Binding, q: FloatArray) -> list[tuple[str, str]]:
    """The sorted, distinct name pairs in collision at ``q``."""
    world.bind(binding)
    if not pin.computeCollisions(world.model, world.data, world.manager, q, True):
        return []
    pin.computeCollisions(world.model, world.data, world.geometry, world.geometry_data, q, False)
    results = world.geometry_data.collisionResults
    found = {_names(world, k)[0] for k in binding.active_indices if results[k].isCollision()}
    return sorted(found)


def contacts(world: CollisionWorld, binding: Binding, q: FloatArray) -> list[Contact]:
    """One contact per colliding geometry pair at ``q``, sorted by pair names."""
    world.bind(binding)
    if not pin.computeCollisions(world.model, world.data, world.manager, q, True):
        return []
    pin.computeCollisions(world.model, world.data, world.geometry, world.geometry_data, q, False)
    results = world.geometry_data.collisionResults
    hits = [k for k in binding.active_indices if results[k].isCollision()]
    request = coal.CollisionRequest()  # contact points on; the hot-path requests have them off
    out: list[Contact] = []
    for k in hits:
        pin.computeCollision(world.geometry, world.geometry_data, k, request)
        result = results[k]
        if not result.isCollision():
            continue
        pair, swapped = _names(world, k)
        contact = result.getContact(0)
        normal = np.array(contact.normal, dtype=float)
        out.append(
            Contact(
                pair,
                np.array(contact.pos, dtype=float),
                -normal if swapped else normal,
                float(abs(contact.penetration_depth)),
            )
        )
    out.sort(key=lambda c: c.pair)
    return out


def clearance(
    world: CollisionWorld,
    binding: Binding,
    q: FloatArray,
    world_objects: frozenset[str],
    include: PairSet = "all",
) -> Clearance:
    """Minimum distance over the active pairs selected by ``include``.

    Branch and bound: the broadphase pass updates every geometry's world AABB;
    the distance between two AABBs bounds the pair's distance from below, so
    exact (narrowphase) distances are computed in order of that bound and
    stop once the bound reaches the best distance found. In collision, every
    pair with overlapping AABBs is evaluated, for the deepest penetration.
    """
    world.bind(binding)
    indices = np.asarray(binding.active_indices, dtype=int)
    if include != "all" and len(indices):
        is_world = np.array([name in world_objects for name in world.owners], dtype=bool)
        first, second = world.pairs[indices].T
        touches_world = is_world[first] | is_world[second]
        indices = indices[touches_world if include == "world" else ~touches_world]
    if not len(indices):
        return Clearance(float("inf"), None)
    pin.computeCollisions(world.model, world.data, world.manager, q, True)  # AABBs
    low = np.array([box.min_ for box in world.aabbs])
    high = np.array([box.max_ for box in world.aabbs])
    first, second = world.pairs[indices].T
    gap = np.maximum(0.0, np.maximum(low[first] - high[second], low[second] - high[first]))
    bounds = np.sqrt(np.einsum("ij,ij->i", gap, gap))
    best, best_k, points = float("inf"), -1, None
    for o in np.argsort(bounds, kind="stable"):
        bound = bounds[o]
        if bound >= best and bound > 0.0:
            break
        k = int(indices[o])
        result = pin.computeDistance(world.geometry, world.geometry_data, k)
        if result.min_distance < best:
            best, best_k = float(result.min_distance), k
            points = (
                np.array(result.getNearestPoint1(), dtype=float),
                np.array(result.getNearestPoint2(), dtype=float),
            )
    assert points is not None
    pair, swapped = _names(world, best_k)
    return Clearance(best, pair, (points[1], points[0]) if swapped else points)
