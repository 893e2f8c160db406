"""Planning scenes with world objects inflated by a safety margin (padding).

A sampling planner validates states a few centimetres apart, so its paths may
skim an obstacle's edge between two checked states by a fraction of a
millimetre, which a later dense check can miss as well. Planning among
obstacles inflated by a few millimetres (MoveIt's "padding") keeps the path
clear of such grazes; the result is still accepted only after the dense
re-check in the true scene. Boxes, cylinders and spheres grow by the padding
on every side; meshes are kept as they are.
"""

from __future__ import annotations

from collections.abc import Iterable

from taskc.scene import Box, CollisionObject, Cylinder, PlanningScene, Shape, Sphere


def padded_scene(
    scene: PlanningScene, padding: float, moving_links: Iterable[str] | None = None
) -> PlanningScene:
    """``scene`` with every world object's shape grown by ``padding`` metres.

    The state, attached objects and allowed collisions are unchanged (entries
    name the objects, so they apply to the inflated ones as well).

    Args:
        scene: The true scene.
        padding: Metres added on every side.
        moving_links: If given, the links the planned group moves; the other
            links keep their place, so their contacts with the (inflated)
            objects are allowed: a robot base standing on a table stays valid.
    """
    if padding <= 0.0 or not scene.objects:
        return scene
    objects = [
        CollisionObject(o.name, _grown(o.shape, padding), o.pose, o.subframes)
        for o in scene.objects.values()
    ]
    # The whole ACM as it is (the constructor would merge it onto the robot's default
    # and bring back entries that allow_all or forbid_all dropped).
    padded = PlanningScene(scene.robot, scene.q, objects, scene.attached.values()).with_acm(
        scene.acm
    )
    if moving_links is None:
        return padded
    moving = set(moving_links)
    static = sorted(link for link in scene.links if link not in moving)
    return padded.allow(static, sorted(scene.objects)) if static else padded


def _grown(shape: Shape, padding: float) -> Shape:
    if isinstance(shape, Box):
        x, y, z = shape.size
        return Box((x + 2 * padding, y + 2 * padding, z + 2 * padding))
    if isinstance(shape, Cylinder):
        return Cylinder(shape.radius + padding, shape.height + 2 * padding)
    if isinstance(shape, Sphere):
        return Sphere(shape.radius + padding)
    return shape
