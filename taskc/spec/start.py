"""The task's start: its robot state and the objects the robot holds from the start on."""

from __future__ import annotations

from typing import Annotated, Self

from pydantic import Field, model_validator

from taskc.spec.fields import Name, Names, Number, discriminator, spec_error, tag
from taskc.spec.geometry import JointState, state_kind
from taskc.spec.scene import HeldObjects


class StartSpec(JointState):
    """The start as a mapping: named states, joint values and the objects held."""

    joints: dict[Name, Number] = Field(
        default_factory=dict,
        description="Joint positions by joint name (rad or m), applied after 'named'.",
    )
    attached: HeldObjects = Field(
        default_factory=dict,
        description="Objects of the scene held by the robot at the start, at their scene "
        "pose: {object: link} or {object: {link, touch_links}} (MoveIt's attached objects).",
    )

    @model_validator(mode="after")
    def _not_empty(self) -> Self:
        if not (self.joints or self.named or self.attached):
            raise spec_error("a start mapping needs 'named', 'joints' or 'attached'")
        return self


StartState = Annotated[
    Annotated[Name, tag("named")]
    | Annotated[Names, tag("several")]
    | Annotated[StartSpec, tag("joints")],
    discriminator(
        state_kind,
        "robot_state_type",
        "a named state, a list of named states, or {named, joints, attached}",
    ),
]
"""The task's start: ``ready``, ``[ready, close]`` or ``{named, joints, attached}``."""
