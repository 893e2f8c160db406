"""FixCollisionObjects: push world objects out of collision with the robot (MTC)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import pinocchio as pin

from taskc.core.context import InitContext
from taskc.core.cost import CostFunction, CostTerm
from taskc.core.flags import Direction
from taskc.core.propagating import PropagatingEitherWay
from taskc.core.properties import PropertyError
from taskc.core.solution import Marker, SubTrajectory
from taskc.core.state import InterfaceState
from taskc.scene import PlanningScene
from taskc.stages._gen_common import declare_marker_ns, pairs_text, scene_of, with_cost

__all__ = ["FixCollisionObjects"]

_TOLERANCE = 1e-3
"""Extra distance (m) an object is pushed beyond the contact depth (MTC's 1 mm)."""
_MAX_ROUNDS = 100


class FixCollisionObjects(PropagatingEitherWay):
    """Moves world objects that the robot penetrates until the state is collision-free.

    Each round collision-checks the scene; per colliding pair with a world object,
    the object is shifted along the contact normal (away from the robot) by the
    penetration depth plus 1 mm, or along ``direction`` by the same distance. A
    penetration deeper than ``max_penetration`` fails with ``"penetration of 0.05 m
    between panda_hand – box exceeds max_penetration 0.04"``; a collision not
    involving a world object (robot with itself, or with an attached object) fails
    with ``"cannot fix collision between a – b: no world object"``. Every
    correction gets an ``"arrow"`` marker (``data``: ``start``, ``vector``,
    ``failed``). The cost is 0.

    Args:
        name: The stage's name.
        max_penetration: Deepest penetration (m) that is corrected (required).
        direction: Push direction in the world frame (default: the contact normal).
        propagate: FORWARD, BACKWARD, or None (resolved from the neighbours); named
            after the YAML key, because ``direction`` is the push.
        marker_ns: Namespace of the markers (default: the name).
        cost: The cost term (YAML ``cost``; a CostTerm, callable or constant).
        **kwargs: Passed on to ``Stage``.

    Properties:
        max_penetration (float): required.
        direction (tuple | None): optional push direction.
    """

    def __init__(
        self,
        name: str = "fix collisions of objects",
        *,
        max_penetration: float | None = None,
        direction: Sequence[float] | None = None,
        propagate: Direction | None = None,
        marker_ns: str | None = None,
        cost: CostTerm | CostFunction | float | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(name, propagate, **with_cost(cost, kwargs))
        declare_marker_ns(self, marker_ns)
        p = self.properties
        p.declare("max_penetration", float, description="Deepest penetration corrected (m).")
        p.declare("direction", tuple, description="Push direction in the world (default: normal).")
        if max_penetration is not None:
            p.set("max_penetration", max_penetration)
        if direction is not None:
            p.set("direction", tuple(float(v) for v in direction))

    def init(self, ctx: InitContext) -> None:
        """Require max_penetration; the direction must not be zero."""
        super().init(ctx)
        try:
            self.require("max_penetration", anonymous=True)
        except PropertyError as exc:
            ctx.error(self, exc.message)
        direction = self.properties.get("direction", None)
        if direction is not None and np.linalg.norm(direction) == 0.0:
            ctx.error(self, "direction has zero length")

    def fix(self, scene: PlanningScene) -> tuple[PlanningScene, SubTrajectory]:
        """The scene with objects pushed out, and the solution (a failure if impossible)."""
        p = self.properties
        limit = float(p.get("max_penetration"))
        given = p.get("direction", None)
        push = None if given is None else np.asarray(given, dtype=float) / np.linalg.norm(given)
        objects = set(scene.objects)
        markers: list[Marker] = []
        for _ in range(_MAX_ROUNDS):
            contacts = scene.contacts()
            if not contacts:
                return scene, SubTrajectory(cost=0.0, markers=markers)
            for contact in contacts:
                a, b = contact.pair
                if b in objects:
                    name, normal = b, contact.normal
                elif a in objects:
                    name, normal = a, -contact.normal
                else:
                    comment = (
                        f"cannot fix collision between {pairs_text([contact.pair])}: "
                        "no world object"
                    )
                    return scene, _failure(comment, markers)
                depth = contact.depth
                failed = depth > limit
                direction = normal if push is None else push
                vector = direction * (depth + _TOLERANCE)
                markers.append(
                    Marker(
                        "arrow",
                        f"fix {name}",
                        {
                            "start": [float(v) for v in contact.position],
                            "vector": [float(v) for v in vector],
                            "failed": failed,
                        },
                    )
                )
                if failed:
                    comment = (
                        f"penetration of {depth:.3g} m between {pairs_text([contact.pair])} "
                        f"exceeds max_penetration {limit:g}"
                    )
                    return scene, _failure(comment, markers)
                pose = scene.objects[name].pose
                scene = scene.move_object(name, pin.SE3(pose.rotation, pose.translation + vector))
        pairs = pairs_text(c.pair for c in scene.contacts())
        return scene, _failure(
            f"still in collision after {_MAX_ROUNDS} corrections: {pairs}", markers
        )

    def compute_forward(self, start: InterfaceState) -> None:
        """Fix the start scene."""
        scene, solution = self.fix(scene_of(start.scene))
        self.send_forward(start, InterfaceState(scene), solution)

    def compute_backward(self, end: InterfaceState) -> None:
        """Fix the end scene."""
        scene, solution = self.fix(scene_of(end.scene))
        self.send_backward(InterfaceState(scene), end, solution)


def _failure(comment: str, markers: list[Marker]) -> SubTrajectory:
    solution = SubTrajectory.failure(comment)
    solution.markers.extend(markers)
    return solution
