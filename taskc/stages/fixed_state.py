"""FixedState: spawns a given scene once, a failure if it collides (MTC FixedState)."""

from __future__ import annotations

from typing import Any

import numpy as np

from taskc.core.context import InitContext
from taskc.errors import TaskcError
from taskc.scene import PlanningScene
from taskc.spec.stages.states import FixedStateSpec
from taskc.stages._gen_common import StateSpec, apply_state, error_text, robot_of
from taskc.stages._gen_state import SceneGenerator

__all__ = ["FixedState"]


class FixedState(SceneGenerator):
    """Spawns ``scene`` (with ``state`` applied to its robot) once, with cost 0.

    If the robot collides in that state the solution is a failure
    ``"in collision: a – b, ..."`` with collision markers, unless
    ``ignore_collisions``.

    Args:
        name: The stage's name.
        scene: The scene (the compiler passes the task's scene, or the stage's own).
        state: Named state(s), ``{joint: value}`` or a full state vector applied to
            the scene's robot state; None keeps it.
        ignore_collisions: Accept a state in collision.
        **kwargs: Passed on to ``Stage``.

    Properties:
        ignore_collisions (bool): Spawn the state even if it collides.
    """

    def __init__(
        self,
        name: str = "initial state",
        scene: PlanningScene | None = None,
        state: StateSpec | np.ndarray | None = None,
        *,
        ignore_collisions: bool = FixedStateSpec.default("ignore_collisions"),
        **kwargs: Any,
    ) -> None:
        super().__init__(name, scene, ignore_collisions=ignore_collisions, **kwargs)
        self.state = state
        self._base: PlanningScene | None = scene

    def set_scene(self, scene: PlanningScene) -> None:
        """Spawn ``scene`` (with ``state`` applied)."""
        self._base = scene
        self.scene = scene

    def init(self, ctx: InitContext) -> None:
        """Apply ``state`` to the scene's robot state."""
        self.scene = self._base
        super().init(ctx)
        base = self._base
        if self.state is None or not isinstance(base, PlanningScene):
            return
        try:
            q = apply_state(robot_of(base), np.array(base.q), self.state)
            self.scene = base.with_state(q)
        except (TaskcError, ValueError) as exc:
            text = error_text(exc) if isinstance(exc, TaskcError) else str(exc)
            ctx.error(self, f"invalid state: {text}")
            self.scene = None
