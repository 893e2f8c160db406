"""Scene-editing propagators: ``modify_scene``, ``fix_collision_objects`` and ``noop``."""

from __future__ import annotations

from typing import Annotated, ClassVar, Self

from annotated_types import Len
from pydantic import Field, field_validator, model_validator

from taskc.spec.fields import (
    Name,
    NonNegative,
    OneOrMoreNames,
    SpecModel,
    Vec3,
    norm,
    one_or_many,
    spec_error,
    tag,
)
from taskc.spec.geometry import Pose
from taskc.spec.scene import SceneObject
from taskc.spec.stages.base import (
    NAME_DESCRIPTION,
    RESTRICT_DESCRIPTION,
    DirectedSpec,
    PropagationDirection,
    PropagatorSpec,
    Role,
)


class AttachOp(SpecModel):
    """Attach objects to a robot link: ``{object: bottle, link: panda_link8}``."""

    object: OneOrMoreNames = Field(description="The object or objects.")
    link: Name = Field(description="The robot link they are attached to.")


class DetachOp(SpecModel):
    """Detach objects from the robot: ``{object: bottle}``."""

    object: OneOrMoreNames = Field(description="The object or objects.")
    link: Name | None = Field(
        default=None, description="The link they are attached to (checked if given)."
    )


class CollisionOp(SpecModel):
    """Allow or forbid collisions between objects and links: ``{object: object, with: hand}``."""

    object: OneOrMoreNames = Field(description="Objects or links on one side.")
    with_: OneOrMoreNames | None = Field(
        default=None,
        alias="with",
        description="Objects, links, groups or end effectors (expanded to their links) on "
        "the other side; default: everything.",
    )


Attaches = Annotated[
    Annotated[AttachOp, tag("one")]
    | Annotated[Annotated[tuple[AttachOp, ...], Len(1)], tag("many")],
    one_or_many("an attach {object, link}"),
]
Detaches = Annotated[
    Annotated[DetachOp, tag("one")]
    | Annotated[Annotated[tuple[DetachOp, ...], Len(1)], tag("many")],
    one_or_many("a detach {object}"),
]
CollisionOps = Annotated[
    Annotated[CollisionOp, tag("one")]
    | Annotated[Annotated[tuple[CollisionOp, ...], Len(1)], tag("many")],
    one_or_many("a collision entry {object, with}"),
]

OPERATIONS = ("add", "remove", "move", "attach", "detach", "allow_collisions", "forbid_collisions")
"""The edits of modify_scene, in the order MTC applies them."""


class ModifySceneSpec(DirectedSpec):
    """Edits the planning scene: objects, attachments, allowed collisions (MTC ModifyPlanningScene).

    Edits apply in a fixed order: add, remove, move, attach, detach,
    allow_collisions, forbid_collisions. Backward, the inverse is applied
    (attach ↔ detach, allow ↔ forbid, add → remove; remove and move cannot be
    inverted). The result is collision-checked.
    """

    TYPE: ClassVar[str] = "modify_scene"
    ROLE: ClassVar[Role] = "propagator"
    ENGINE: ClassVar[str | None] = "taskc.stages.modify_scene:ModifyScene"
    name: Name = Field(alias="modify_scene", description=NAME_DESCRIPTION)
    add: dict[Name, SceneObject] | None = Field(
        default=None, description="Objects to add, by name (as in scene.objects)."
    )
    remove: OneOrMoreNames | None = Field(default=None, description="Objects to remove.")
    move: dict[Name, Pose] | None = Field(
        default=None, description="New poses of existing objects, by name."
    )
    attach: Attaches | None = Field(
        default=None, description="{object, link}, or a list: attach objects to a link."
    )
    detach: Detaches | None = Field(
        default=None, description="{object}, or a list: detach objects from the robot."
    )
    allow_collisions: CollisionOps | None = Field(
        default=None, description="{object, with}, or a list: collisions to allow."
    )
    forbid_collisions: CollisionOps | None = Field(
        default=None, description="{object, with}, or a list: collisions to forbid again."
    )

    @model_validator(mode="after")
    def _some_edit(self) -> Self:
        if all(getattr(self, op) is None for op in OPERATIONS):
            raise spec_error(f"modify_scene needs at least one edit: {', '.join(OPERATIONS)}")
        return self


class FixCollisionObjectsSpec(PropagatorSpec):
    """Pushes world objects out of collision with the robot (MTC FixCollisionObjects)."""

    TYPE: ClassVar[str] = "fix_collision_objects"
    ROLE: ClassVar[Role] = "propagator"
    ENGINE: ClassVar[str | None] = "taskc.stages.fix_collision_objects:FixCollisionObjects"
    name: Name = Field(alias="fix_collision_objects", description=NAME_DESCRIPTION)
    max_penetration: NonNegative = Field(
        description="Deepest penetration in m that is corrected; deeper is a failure."
    )
    direction: Vec3 | None = Field(
        default=None,
        description="Direction [x, y, z] objects are pushed along (default: the contact normal).",
    )
    propagate: PropagationDirection | None = Field(
        default=None, description=RESTRICT_DESCRIPTION + " (here 'direction' is the push)."
    )

    @field_validator("direction")
    @classmethod
    def _nonzero(cls, value: tuple[float, ...] | None) -> tuple[float, ...] | None:
        if value is not None and norm(value) == 0.0:
            raise spec_error("direction has zero length")
        return value

    @property
    def restricted_direction(self) -> PropagationDirection | None:
        """The propagation direction the user imposed (``propagate:``), or None."""
        return self.propagate


class NoOpSpec(DirectedSpec):
    """Passes the state through unchanged; carries properties, or always succeeds (MTC NoOp)."""

    TYPE: ClassVar[str] = "noop"
    ROLE: ClassVar[Role] = "propagator"
    ENGINE: ClassVar[str | None] = "taskc.stages.noop:NoOp"
    name: Name = Field(alias="noop", description=NAME_DESCRIPTION)
