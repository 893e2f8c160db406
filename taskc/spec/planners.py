"""Planner (solver) definitions: named instances under ``planners:``, shared by the stages."""

from __future__ import annotations

import re
from typing import Annotated, Any

from pydantic import Field, field_validator

from taskc.errors import unknown_name
from taskc.spec.fields import (
    Bool,
    Fraction,
    Name,
    NonNegative,
    Number,
    Positive,
    PositiveInt,
    SpecModel,
    discriminator,
    first_key,
    spec_error,
    tag,
)
from taskc.spec.ompl_names import MOVEIT_SUFFIX, PLANNER_NAMES

OMPL_DEFAULT = "RRTConnect"
"""The OMPL planner taskc uses when none is named."""


class PlannerCommon(SpecModel):
    """Properties of every planner (MTC ``PlannerInterface``)."""

    timeout: Positive | None = Field(
        default=None,
        description="Planning time limit in s per request; the stage's timeout, if smaller, "
        "wins (default: only the stage's applies).",
    )
    max_velocity_scaling_factor: Fraction = Field(
        default=1.0, description="Scales the robot's velocity limits, in (0, 1]."
    )
    max_acceleration_scaling_factor: Fraction = Field(
        default=1.0, description="Scales the robot's acceleration limits, in (0, 1]."
    )
    max_cartesian_speed: NonNegative = Field(
        default=0.0, description="Limit of a link's Cartesian speed in m/s; 0 = no limit."
    )
    cartesian_speed_limited_link: Name | None = Field(
        default=None, description="The link whose speed max_cartesian_speed limits."
    )


class OmplPlanner(PlannerCommon):
    """A sampling-based OMPL planner (MTC ``PipelinePlanner`` with the ompl pipeline)."""

    ompl: Name = Field(
        description=f"The OMPL geometric planner, e.g. {OMPL_DEFAULT}, RRTstar, BITstar, PRM."
    )
    num_planning_attempts: PositiveInt = Field(
        default=1, description="Independent attempts; the best path is kept."
    )
    goal_joint_tolerance: Positive = Field(
        default=1e-4, description="Joint tolerance of a joint goal (rad or m)."
    )
    goal_position_tolerance: Positive = Field(
        default=1e-4, description="Position tolerance of a pose goal (m)."
    )
    goal_orientation_tolerance: Positive = Field(
        default=1e-4, description="Orientation tolerance of a pose goal (rad)."
    )
    simplify: Bool = Field(default=True, description="Shortcut and smooth the found path.")
    params: dict[Name, Number | Bool | Name] = Field(
        default_factory=dict,
        description="Planner-specific OMPL parameters by name, e.g. {range: 0.2, goal_bias: 0.05}.",
    )

    @field_validator("ompl")
    @classmethod
    def _identifier(cls, value: str) -> str:
        if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", value):
            raise spec_error(f"'{value}' is not an OMPL planner name (e.g. {OMPL_DEFAULT})")
        if value.removesuffix(MOVEIT_SUFFIX) not in PLANNER_NAMES:
            guess = unknown_name("planner", value, PLANNER_NAMES).split("; valid: ")[0]
            raise spec_error(f"{guess}; valid: {', '.join(PLANNER_NAMES)}")
        return value


class CartesianPrecision(SpecModel):
    """How closely a Cartesian path follows the straight line (MoveIt's defaults)."""

    translational: Positive = Field(default=0.001, description="m.")
    rotational: Positive = Field(default=0.01, description="rad.")
    max_resolution: Positive = Field(default=1e-5, description="Finest subdivision of a step.")


class CartesianParams(PlannerCommon):
    """Parameters of the Cartesian straight-line planner (MTC ``CartesianPath``)."""

    step_size: Positive = Field(default=0.01, description="Distance between waypoints in m.")
    precision: CartesianPrecision = Field(
        default_factory=CartesianPrecision, description="Allowed deviation from the line."
    )
    min_fraction: Fraction = Field(
        default=1.0, description="Fraction of the path that must be achieved."
    )


class CartesianPlanner(SpecModel):
    """Straight-line interpolation of a frame's pose: ``{cartesian: {step_size: 0.01}}``."""

    cartesian: CartesianParams = Field(
        default_factory=CartesianParams, description="The planner's parameters."
    )

    @field_validator("cartesian", mode="before", json_schema_input_type=CartesianParams | None)
    @classmethod
    def _empty(cls, value: Any) -> Any:
        return {} if value is None else value


class JointInterpolationParams(PlannerCommon):
    """Parameters of joint-space interpolation (MTC ``JointInterpolationPlanner``)."""

    max_step: Positive = Field(
        default=0.1, description="Largest joint step between waypoints (rad)."
    )
    max_effort: Positive | None = Field(
        default=None, description="Effort written on the first and last waypoint (grippers)."
    )


class JointInterpolationPlanner(SpecModel):
    """Linear interpolation in joint space: ``{joint_interpolation: {max_step: 0.1}}``."""

    joint_interpolation: JointInterpolationParams = Field(
        default_factory=JointInterpolationParams, description="The planner's parameters."
    )

    @field_validator(
        "joint_interpolation", mode="before", json_schema_input_type=JointInterpolationParams | None
    )
    @classmethod
    def _empty(cls, value: Any) -> Any:
        return {} if value is None else value


class PtpParams(PlannerCommon):
    """Parameters of the point-to-point planner (Pilz ``PTP``)."""

    sample_time: Positive = Field(default=0.01, description="Time between waypoints in s.")


class PtpPlanner(SpecModel):
    """Synchronized joint-space motion, trapezoidal profile: ``{ptp: {}}`` (Pilz ``PTP``)."""

    ptp: PtpParams = Field(default_factory=PtpParams, description="The planner's parameters.")

    @field_validator("ptp", mode="before", json_schema_input_type=PtpParams | None)
    @classmethod
    def _empty(cls, value: Any) -> Any:
        return {} if value is None else value


class LinParams(PlannerCommon):
    """Parameters of the straight-line planner (Pilz ``LIN``; its Cartesian limit defaults)."""

    max_trans_vel: Positive = Field(default=1.0, description="Largest speed of the frame, m/s.")
    max_trans_acc: Positive = Field(
        default=2.25, description="Largest acceleration of the frame, m/s²."
    )
    max_rot_vel: Positive = Field(default=1.57, description="Largest rotational speed, rad/s.")
    max_rot_acc: Positive = Field(
        default=3.5325, description="Largest rotational acceleration, rad/s²."
    )
    sample_time: Positive = Field(default=0.01, description="Time between waypoints in s.")


class LinPlanner(SpecModel):
    """A straight Cartesian line, trapezoidal profile: ``{lin: {}}`` (Pilz ``LIN``)."""

    lin: LinParams = Field(default_factory=LinParams, description="The planner's parameters.")

    @field_validator("lin", mode="before", json_schema_input_type=LinParams | None)
    @classmethod
    def _empty(cls, value: Any) -> Any:
        return {} if value is None else value


class MultiPlanner(SpecModel):
    """Try several planners in order per request; the first success wins (MTC ``MultiPlanner``)."""

    multi: Annotated[tuple[Name, ...], Field(min_length=1)] = Field(
        description="Names of planners defined under 'planners:'."
    )


PLANNER_KINDS: dict[str, type[SpecModel]] = {
    "ompl": OmplPlanner,
    "cartesian": CartesianPlanner,
    "joint_interpolation": JointInterpolationPlanner,
    "ptp": PtpPlanner,
    "lin": LinPlanner,
    "multi": MultiPlanner,
}
"""Every planner kind, by the key that introduces it."""


def _planner_kind(value: Any) -> str | None:
    key = first_key(value)
    return key if key in PLANNER_KINDS else None


PlannerSpec = Annotated[
    Annotated[OmplPlanner, tag("ompl")]
    | Annotated[CartesianPlanner, tag("cartesian")]
    | Annotated[JointInterpolationPlanner, tag("joint_interpolation")]
    | Annotated[PtpPlanner, tag("ptp")]
    | Annotated[LinPlanner, tag("lin")]
    | Annotated[MultiPlanner, tag("multi")],
    discriminator(_planner_kind, "planner_kind", "a planner definition"),
]
"""A planner definition: ``{ompl: RRTConnect, ...}``, ``{cartesian: {...}}``, ..."""


def _planner_ref_kind(value: Any) -> str | None:
    if isinstance(value, str):
        return "name"
    return "inline" if isinstance(value, dict) else None


PlannerRef = Annotated[
    Annotated[Name, tag("name")] | Annotated[PlannerSpec, tag("inline")],
    discriminator(
        _planner_ref_kind,
        "planner_ref",
        "a planner name (from 'planners:') or a planner definition",
    ),
]
"""A stage's planner: the name of an entry of ``planners:``, or an inline definition."""
