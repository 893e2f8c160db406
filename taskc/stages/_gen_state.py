"""The shared base of CurrentState and FixedState: spawn one given scene, once."""

from __future__ import annotations

from typing import Any

from taskc.core.context import InitContext
from taskc.core.cost import CostFunction, CostTerm
from taskc.core.generator import Generator
from taskc.core.solution import SubTrajectory
from taskc.core.state import InterfaceState
from taskc.scene import PlanningScene
from taskc.stages._gen_common import (
    collision_markers,
    declare_marker_ns,
    pairs_text,
    penetrating_pairs,
    with_cost,
)

__all__ = ["SceneGenerator"]


class SceneGenerator(Generator):
    """Spawns ``scene`` once with cost 0; a failure if its robot state collides.

    Args:
        name: The stage's name.
        scene: The scene to spawn (may be set later with ``set_scene``).
        ignore_collisions: Spawn the scene even if the robot state collides.
        marker_ns: Namespace of the markers (default: the name).
        cost: The cost term (YAML ``cost``; a CostTerm, callable or constant).
        **kwargs: Passed on to ``Stage``.
    """

    collision_prefix = "in collision"
    """How a colliding state's failure comment starts (the pairs follow)."""

    def __init__(
        self,
        name: str,
        scene: PlanningScene | None = None,
        *,
        ignore_collisions: bool = False,
        marker_ns: str | None = None,
        cost: CostTerm | CostFunction | float | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(name, **with_cost(cost, kwargs))
        declare_marker_ns(self, marker_ns)
        self.properties.declare(
            "ignore_collisions",
            bool,
            default=False,
            description="Spawn the state even if it is in collision.",
        )
        self.properties.set("ignore_collisions", ignore_collisions)
        self.scene = scene
        self._ran = False

    def set_scene(self, scene: PlanningScene) -> None:
        """Spawn ``scene`` (MTC ``setState``)."""
        self.scene = scene

    def reset(self) -> None:
        """Allow spawning again."""
        super().reset()
        self._ran = False

    def init(self, ctx: InitContext) -> None:
        """Check that there is a scene to spawn."""
        super().init(ctx)
        if self.scene is None:
            ctx.error(self, self.missing_scene_message())
        elif not isinstance(self.scene, PlanningScene):
            ctx.error(self, f"scene must be a PlanningScene, not {type(self.scene).__name__}")

    def missing_scene_message(self) -> str:
        """The init error when no scene is given."""
        return "no scene to spawn: give a PlanningScene"

    def can_compute(self) -> bool:
        """Once, if there is a scene."""
        return not self._ran and self.scene is not None

    def compute(self) -> None:
        """Spawn the scene, as a failure naming the colliding pairs if it collides."""
        self._ran = True
        scene = self.scene
        assert scene is not None
        solution = SubTrajectory(cost=0.0)
        if not self.properties.get("ignore_collisions"):
            pairs = penetrating_pairs(scene)
            if pairs:
                solution = SubTrajectory.failure(f"{self.collision_prefix}: {pairs_text(pairs)}")
                solution.markers.extend(collision_markers(pairs))
        self.spawn(InterfaceState(scene), solution)
