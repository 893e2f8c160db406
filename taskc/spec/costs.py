"""Cost terms of the task language (MTC ``cost::`` terms), set per stage with ``cost:``."""

from __future__ import annotations

from typing import Annotated, Any, Literal, Self

from pydantic import Field, model_validator

from taskc.spec.fields import (
    Bool,
    Name,
    Names,
    Number,
    SpecModel,
    discriminator,
    first_key,
    spec_error,
    tag,
)
from taskc.spec.geometry import RobotState

CostMode = Literal["auto", "start_interface", "end_interface", "trajectory"]
"""MTC's ``TrajectoryCostTerm::Mode``: which states of a solution a term looks at."""


class PathLengthParams(SpecModel):
    """Parameters of ``path_length``: which joints count, and how much."""

    joints: Names | None = Field(
        default=None, description="Only these joints count (default: all joints)."
    )
    weights: dict[Name, Number] | None = Field(
        default=None, description="Per-joint weights of the joint distance (default: all 1)."
    )

    @model_validator(mode="after")
    def _one_selection(self) -> Self:
        if self.joints is not None and self.weights is not None:
            raise spec_error("give joints or weights, not both", at="weights")
        return self


class _BareName(SpecModel):
    """A term that may be written as its bare name (``cost: path_length``)."""

    @model_validator(mode="before")
    @classmethod
    def _bare(cls, data: Any) -> Any:
        if isinstance(data, str) and data in cls.model_fields:
            return {data: None}
        return data


class PathLength(_BareName):
    """Sum of joint-space distances between consecutive waypoints (MTC ``PathLength``)."""

    path_length: PathLengthParams | None = Field(
        default=None, description="Optional joint selection or weights."
    )


class TrajectoryDuration(_BareName):
    """The trajectory's duration in s (MTC ``TrajectoryDuration``)."""

    trajectory_duration: None = Field(default=None, description="Takes no parameters.")


class LinkMotion(SpecModel):
    """Path length (m) travelled by a link's origin (MTC ``LinkMotion``)."""

    link_motion: Name = Field(description="The link whose translation is summed.")


class LinkRotation(SpecModel):
    """Total rotation (rad) of a link along the trajectory (MTC ``LinkRotation``)."""

    link_rotation: Name = Field(description="The link whose rotation is summed.")


class DistanceToReferenceParams(SpecModel):
    """Parameters of ``distance_to_reference``."""

    reference: RobotState = Field(
        description="The reference state: a named state or {joints: {name: value}}."
    )
    mode: CostMode = Field(
        default="auto",
        description="auto: average over the trajectory if there is one, else the start state.",
    )
    weights: dict[Name, Number] | None = Field(
        default=None, description="Per-joint weights (default: all 1)."
    )


class DistanceToReference(SpecModel):
    """Joint distance of a state (or the average over waypoints) to a reference."""

    distance_to_reference: DistanceToReferenceParams = Field(
        description="The reference state, mode and weights."
    )


class ClearanceParams(SpecModel):
    """Parameters of ``clearance`` (MTC ``Clearance``)."""

    with_world: Bool = Field(
        default=True, description="Distances to world objects (else: robot self-distances)."
    )
    cumulative: Bool = Field(
        default=False, description="Sum of pairwise distances instead of the minimum."
    )
    group_property: Name = Field(
        default="group", description="The property that names the group to measure."
    )
    mode: CostMode = Field(default="auto", description="Which states are measured.")


class Clearance(_BareName):
    """Inverse clearance ``1 / (d + 1e-5)`` to obstacles; a collision costs infinity."""

    clearance: ClearanceParams | None = Field(
        default=None, description="Optional parameters; defaults as in MTC."
    )


class Constant(SpecModel):
    """A fixed cost for every solution of the stage (MTC ``cost::Constant``)."""

    constant: Number = Field(description="The cost.")


COST_TERMS: dict[str, type[SpecModel]] = {
    "path_length": PathLength,
    "trajectory_duration": TrajectoryDuration,
    "link_motion": LinkMotion,
    "link_rotation": LinkRotation,
    "distance_to_reference": DistanceToReference,
    "clearance": Clearance,
    "constant": Constant,
}
"""Every cost term, by its YAML name."""

PARAMETERLESS = ("path_length", "trajectory_duration", "clearance")
"""Terms that may be written as a bare name: ``cost: path_length``."""


def _cost_kind(value: Any) -> str | None:
    if isinstance(value, str):
        return value if value in PARAMETERLESS else None
    key = first_key(value)
    if key in COST_TERMS:
        return key
    return None


CostTerm = Annotated[
    Annotated[PathLength, tag("path_length")]
    | Annotated[TrajectoryDuration, tag("trajectory_duration")]
    | Annotated[LinkMotion, tag("link_motion")]
    | Annotated[LinkRotation, tag("link_rotation")]
    | Annotated[DistanceToReference, tag("distance_to_reference")]
    | Annotated[Clearance, tag("clearance")]
    | Annotated[Constant, tag("constant")],
    discriminator(_cost_kind, "cost_term", "a cost term"),
]
"""A cost term: ``path_length``, ``{link_motion: panda_hand}``, ``{constant: 2.0}``, ..."""
