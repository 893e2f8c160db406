"""Stages that generate a fixed start state: ``current_state`` and ``fixed_state``."""

from __future__ import annotations

from typing import ClassVar

from pydantic import Field

from taskc.spec.fields import Bool, Name, Positive
from taskc.spec.geometry import RobotState
from taskc.spec.scene import SceneSpec
from taskc.spec.stages.base import NAME_DESCRIPTION, Role, StageSpec


class CurrentStateSpec(StageSpec):
    """Spawns the task's ``start`` state in its ``scene``, once (MTC CurrentState)."""

    TYPE: ClassVar[str] = "current_state"
    ROLE: ClassVar[Role] = "generator"
    ENGINE: ClassVar[str | None] = "taskc.stages.current_state:CurrentState"
    name: Name = Field(alias="current_state", description=NAME_DESCRIPTION)
    timeout: Positive | None = Field(
        default=3.0, description="Time limit in s to acquire the current state."
    )


class FixedStateSpec(StageSpec):
    """Spawns a given state once; marked a failure if it collides (MTC FixedState)."""

    TYPE: ClassVar[str] = "fixed_state"
    ROLE: ClassVar[Role] = "generator"
    ENGINE: ClassVar[str | None] = "taskc.stages.fixed_state:FixedState"
    name: Name = Field(alias="fixed_state", description=NAME_DESCRIPTION)
    state: RobotState | None = Field(
        default=None,
        description="The robot state: named state(s) or {joints: {name: value}} "
        "(default: the task's start).",
    )
    scene: SceneSpec | None = Field(
        default=None,
        description="The world objects of this state, or a path to a scene file "
        "(default: the task's scene).",
    )
    ignore_collisions: Bool = Field(
        default=False, description="Accept the state even if it is in collision."
    )
