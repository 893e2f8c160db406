"""Position and joint path constraints of the task language (MoveIt's, field for field)."""

from __future__ import annotations

from typing import Annotated, Self

from pydantic import Field, model_validator

from taskc.spec.fields import (
    RPY,
    Name,
    NonNegative,
    Number,
    Positive,
    SpecModel,
    Vec3,
    one_or_many,
    spec_error,
    tag,
)

PositiveVec3 = Annotated[tuple[Positive, Positive, Positive], Field()]


class PositionConstraint(SpecModel):
    """MoveIt's position constraint: a point on a link stays inside a box or a sphere.

    The point is ``target_point_offset`` in the link's frame; the region is a
    box (``box: [x, y, z]``, full sizes) or a sphere (``sphere: radius``)
    centred at ``xyz`` in the world, the box turned by ``rpy``. MoveIt's
    ``constraint_region`` with one primitive.
    """

    link: Name = Field(description="The link, tool frame or attached object carrying the point.")
    target_point_offset: Vec3 = Field(
        default=(0.0, 0.0, 0.0), description="The constrained point in the link's frame (m)."
    )
    box: PositiveVec3 | None = Field(
        default=None, description="Region: a box of these full sizes [x, y, z] (m)."
    )
    sphere: Positive | None = Field(
        default=None, description="Region: a sphere of this radius (m)."
    )
    xyz: Vec3 = Field(description="Centre of the region in the world frame (m).")
    rpy: RPY = Field(
        default=(0.0, 0.0, 0.0), description="Rotation of the box [roll, pitch, yaw] (rad)."
    )
    weight: NonNegative = Field(
        default=1.0, description="MoveIt's relative importance; recorded, not used by the check."
    )

    @model_validator(mode="after")
    def _one_region(self) -> Self:
        if (self.box is None) == (self.sphere is None):
            raise spec_error("give the region as box: [x, y, z] or as sphere: radius", at="box")
        return self


class JointConstraint(SpecModel):
    """MoveIt's joint constraint: ``position - tolerance_below <= q <= position + above``.

    ``above`` is ``tolerance_above``; continuous joints are not wrapped.
    """

    joint: Name = Field(description="The joint.")
    position: Number = Field(description="The wanted position (rad or m).")
    tolerance_above: NonNegative = Field(description="Allowed excess above position.")
    tolerance_below: NonNegative = Field(description="Allowed shortfall below position.")
    weight: NonNegative = Field(
        default=1.0, description="MoveIt's relative importance; recorded, not used by the check."
    )


PositionConstraints = Annotated[
    Annotated[PositionConstraint, tag("one")]
    | Annotated[tuple[PositionConstraint, ...], tag("many")],
    one_or_many("a position constraint"),
]

JointConstraints = Annotated[
    Annotated[JointConstraint, tag("one")] | Annotated[tuple[JointConstraint, ...], tag("many")],
    one_or_many("a joint constraint"),
]
