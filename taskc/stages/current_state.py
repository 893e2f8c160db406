"""CurrentState: spawns the task's start scene once (MTC CurrentState)."""

from __future__ import annotations

from typing import Any

from taskc.scene import PlanningScene
from taskc.spec.stages.states import CurrentStateSpec
from taskc.stages._gen_state import SceneGenerator

__all__ = ["CurrentState"]


class CurrentState(SceneGenerator):
    """The task's start state: its ``start`` robot state in its ``scene``, spawned once.

    MTC asks a ROS service for the current planning scene; taskc has no robot to ask,
    so the compiler hands the start scene in. The state is spawned with cost 0; if the
    robot collides in it, the solution is a failure
    ``"start state in collision: panda_link7 – object"`` with a collision marker per
    pair, unless ``ignore_collisions``.

    Args:
        name: The stage's name.
        scene: The start scene.
        ignore_collisions: Accept a start state in collision.
        timeout: Kept for MTC compatibility (seconds to acquire the scene; unused).
        **kwargs: Passed on to ``Stage`` (``cost_term``, ``forward_properties``).

    Properties:
        timeout (float): Time to acquire the current scene (unused here).
        ignore_collisions (bool): Spawn the state even if it collides.
    """

    collision_prefix = "start state in collision"

    def __init__(
        self,
        name: str = "current state",
        scene: PlanningScene | None = None,
        *,
        ignore_collisions: bool = False,
        timeout: float | None = CurrentStateSpec.default("timeout"),
        **kwargs: Any,
    ) -> None:
        super().__init__(
            name, scene, ignore_collisions=ignore_collisions, timeout=timeout, **kwargs
        )

    def missing_scene_message(self) -> str:
        """The init error when the compiler gave no start scene."""
        return "no start scene: CurrentState needs the task's start scene (scene=...)"
