"""Poses, frames, directions, distances, robot states and path constraints of the task language."""

from __future__ import annotations

from typing import Annotated, Any, Literal, Self

from annotated_types import Len
from pydantic import AfterValidator, BeforeValidator, Field, model_validator

from taskc.spec.constraints import JointConstraints, PositionConstraints
from taskc.spec.fields import (
    RPY,
    Name,
    Names,
    NonNegative,
    Number,
    Positive,
    Quat,
    SpecModel,
    Vec3,
    discriminator,
    length,
    norm,
    one_or_many,
    spec_error,
    tag,
)

QUAT_TOLERANCE = 1e-3
"""How far from 1 the norm of a quaternion may be (rounded values are fine)."""


class Transform(SpecModel):
    """A rigid transform: a translation and a rotation given as ``rpy`` or ``quat``."""

    xyz: Vec3 = Field(default=(0.0, 0.0, 0.0), description="Translation [x, y, z] in m.")
    rpy: RPY | None = Field(
        default=None,
        description="Rotation as [roll, pitch, yaw] in rad, as in URDF: "
        "R = Rz(yaw)·Ry(pitch)·Rx(roll). Give rpy or quat, not both; neither: no rotation.",
    )
    quat: Quat | None = Field(
        default=None, description="Rotation as a unit quaternion [x, y, z, w]."
    )

    @model_validator(mode="after")
    def _one_rotation(self) -> Self:
        if self.rpy is not None and self.quat is not None:
            raise spec_error("give the rotation as rpy or as quat, not both", at="quat")
        if self.quat is not None:
            n = norm(self.quat)
            if abs(n - 1.0) > QUAT_TOLERANCE:
                raise spec_error(
                    f"quat must be a unit quaternion [x, y, z, w]; its norm is {n:.4g}", at="quat"
                )
        return self

    @property
    def has_rotation(self) -> bool:
        """True when the rotation was given (``rpy`` or ``quat``)."""
        return self.rpy is not None or self.quat is not None


class Pose(Transform):
    """A pose ``{frame, xyz, rpy}`` or ``{frame, xyz, quat}`` (m, rad)."""

    frame: Name = Field(
        default="world",
        description="The reference frame: 'world', a robot link, a scene object or "
        "'object/subframe'.",
    )


class IkFrameSpec(Transform):
    """A frame fixed to a link or object: ``{link, xyz, rpy}`` (MTC ``setIKFrame``)."""

    link: Name = Field(description="The robot link (or attached object) the frame is fixed to.")


IkFrame = Annotated[
    Annotated[Name, tag("link")] | Annotated[IkFrameSpec, tag("offset")],
    discriminator(
        lambda v: "link" if isinstance(v, str) else "offset" if isinstance(v, dict) else None,
        "ik_frame_type",
        "a link name or {link, xyz, rpy}",
    ),
]
"""The frame that is moved to the target: a link name, or a link plus an offset."""


# -- directions and distances ----------------------------------------------------------


class Direction(SpecModel):
    """A motion direction: a twist ``{frame, linear, angular}`` or joint deltas ``{joints}``.

    Mirrors MTC's ``MoveRelative::setDirection``: a ``linear`` part alone is a
    ``Vector3Stamped`` (translation), ``linear`` and/or ``angular`` a
    ``TwistStamped`` (rotation in rad about the frame's axes), ``joints`` a map of
    joint deltas (rad or m).
    """

    frame: Name = Field(default="world", description="The frame the vectors are expressed in.")
    linear: Vec3 | None = Field(default=None, description="Translation [x, y, z] (m).")
    angular: Vec3 | None = Field(default=None, description="Rotation vector [x, y, z] (rad).")
    joints: dict[Name, Number] | None = Field(
        default=None, description="Joint deltas by joint name (rad or m), instead of a twist."
    )

    @model_validator(mode="after")
    def _not_zero(self) -> Self:
        if self.joints is not None:
            if self.linear is not None or self.angular is not None:
                raise spec_error("give joint deltas or a linear/angular motion, not both", "joints")
            if "frame" in self.model_fields_set:
                raise spec_error("joint deltas take no frame", at="frame")
            if not self.joints:
                raise spec_error("joint deltas are empty: name at least one joint", at="joints")
            if all(v == 0.0 for v in self.joints.values()):
                raise spec_error("direction has zero length: every joint delta is 0", at="joints")
            return self
        if self.linear is None and self.angular is None:
            raise spec_error("a direction needs 'linear', 'angular' or 'joints'")
        if norm(self.linear or (0.0,)) == 0.0 and norm(self.angular or (0.0,)) == 0.0:
            raise spec_error(
                "direction has zero length: give a non-zero linear or angular part",
                at="linear" if self.linear is not None else "angular",
            )
        return self


def _range_length(value: Any) -> Any:
    if isinstance(value, list | tuple) and len(value) != 2:
        raise spec_error(f"expected 2 numbers [min, max], got {len(value)}")
    return value


def _check_range(value: tuple[float, ...]) -> tuple[float, ...]:
    low, high = value
    if low > high:
        raise spec_error(f"min distance {low:g} is greater than max distance {high:g}")
    if high == 0.0:
        raise spec_error("max distance must be greater than 0")
    return value


DistanceRange = Annotated[
    Annotated[tuple[NonNegative, ...], Len(2, 2)],
    BeforeValidator(_range_length),
    AfterValidator(_check_range),
]

Distance = Annotated[
    Annotated[Positive, tag("exact")] | Annotated[DistanceRange, tag("range")],
    discriminator(
        lambda v: "range" if isinstance(v, list | tuple) else "exact",
        "distance_type",
        "a distance in m, or [min, max]",
    ),
]
"""``d`` (move exactly d) or ``[min, max]`` (accept any reached distance ≥ min, aim at max)."""


def distance_bounds(distance: float | tuple[float, ...] | None) -> tuple[float, float]:
    """MTC's ``(min_distance, max_distance)`` for a ``distance`` value.

    ``None`` gives MTC's defaults ``(-1, 0)``: move along the full direction
    vector, and the planner must succeed. A single ``d`` gives ``(-1, d)``: the
    direction is scaled to ``d`` and must be travelled fully (MTC turns
    ``min == max`` into ``min = -1``).

    Args:
        distance: The ``distance`` value of a stage spec.

    Returns:
        ``(min_distance, max_distance)`` in m (or rad for pure rotations).
    """
    if distance is None:
        return (-1.0, 0.0)
    if isinstance(distance, tuple):
        low, high = distance
        return (-1.0, high) if low == high else (low, high)
    return (-1.0, distance)


# -- robot states and goals ----------------------------------------------------------------


NamedStates = Annotated[
    Annotated[Name, tag("one")] | Annotated[Names, tag("many")],
    one_or_many("a named state"),
]


class JointState(SpecModel):
    """Joint values by name, optionally on top of named states."""

    joints: dict[Name, Number] = Field(
        description="Joint positions by joint name (rad or m).", min_length=1
    )
    named: NamedStates | None = Field(
        default=None,
        description="Named states (from the robot config) applied before 'joints'.",
    )


def state_kind(value: Any) -> str | None:
    """The tag of a robot state written as a name, a list of names or a mapping."""
    if isinstance(value, str):
        return "named"
    if isinstance(value, list | tuple):
        return "several"
    if isinstance(value, dict):
        return "joints"
    return None


RobotState = Annotated[
    Annotated[Name, tag("named")]
    | Annotated[Names, tag("several")]
    | Annotated[JointState, tag("joints")],
    discriminator(
        state_kind,
        "robot_state_type",
        "a named state, a list of named states, or {joints: {name: value}}",
    ),
]
"""A robot state: ``ready``, ``[ready, open]`` (one per group) or ``{joints: {j: v}}``."""


def _goal_kind(value: Any) -> str | None:
    if isinstance(value, str):
        return "named"
    if isinstance(value, dict):
        return "joints" if "joints" in value else "pose"
    return None


Goal = Annotated[
    Annotated[Name, tag("named")]
    | Annotated[JointState, tag("joints")]
    | Annotated[Pose, tag("pose")],
    discriminator(
        _goal_kind,
        "goal_type",
        "a named state, {joints: {name: value}} or a pose {frame, xyz, rpy}",
    ),
]
"""A ``move_to`` goal: a named state, a joint map, or a pose of the ik_frame.

A pose without ``rpy``/``quat`` is a point goal (MTC ``PointStamped``): the
ik_frame keeps its current orientation.
"""


# -- path constraints ----------------------------------------------------------------------------


class OrientationConstraint(SpecModel):
    """MoveIt's orientation constraint: keep a link's orientation within per-axis tolerances.

    The error is the rotation from the target orientation to the link's current
    one, expressed in the target frame as XYZ Euler angles or as a rotation
    vector; each component's absolute value must stay within its tolerance
    (MoveIt's ``OrientationConstraint::decide``). ``tolerance: [0.1, 0.1, 3.1416]``
    keeps a bottle upright and lets it turn freely about its own z axis. The
    sampling planner keeps 1 % inside each tolerance, so that the straight lines
    between its states stay inside too; a start or goal in the outermost 1 % is
    therefore refused by it. The dense re-check and ``taskc check`` hold the
    tolerance itself.
    """

    link: Name = Field(description="The link or attached object whose orientation is kept.")
    frame: Literal["world"] = Field(
        default="world",
        description="The frame the target orientation is given in (the world frame).",
    )
    rpy: RPY | None = Field(
        default=None,
        description="Target orientation [roll, pitch, yaw] (rad); default: the orientation "
        "at the start of the motion.",
    )
    quat: Quat | None = Field(default=None, description="Target orientation as [x, y, z, w].")
    tolerance: Annotated[Annotated[tuple[NonNegative, ...], Len(3, 3)], length(3, "[x, y, z]")] = (
        Field(
            description="MoveIt's absolute_x/y/z_axis_tolerance: the largest absolute error "
            "component about x, y and z (rad); π or more leaves that axis free."
        )
    )
    parameterization: Literal["xyz_euler_angles", "xyz_euler", "rotation_vector"] = Field(
        default="xyz_euler_angles",
        description="How the error is expressed: intrinsic XYZ Euler angles (MoveIt's default; "
        "'xyz_euler' is the same) or a rotation vector (angle times axis).",
    )
    weight: NonNegative = Field(
        default=1.0,
        description="MoveIt's relative importance of the constraint; recorded, it does not "
        "change whether a state satisfies it.",
    )

    @model_validator(mode="after")
    def _one_rotation(self) -> Self:
        if self.rpy is not None and self.quat is not None:
            raise spec_error("give the orientation as rpy or as quat, not both", at="quat")
        return self


OrientationConstraints = Annotated[
    Annotated[OrientationConstraint, tag("one")]
    | Annotated[Annotated[tuple[OrientationConstraint, ...], Len(1)], tag("many")],
    one_or_many("an orientation constraint"),
]


class PathConstraints(SpecModel):
    """Constraints that hold along a whole motion (MTC ``path_constraints``, MoveIt's kinds)."""

    orientation: OrientationConstraints | None = Field(
        default=None,
        description="One orientation constraint {link, tolerance, rpy} or a list of them.",
    )
    position: PositionConstraints | None = Field(
        default=None,
        description="One position constraint {link, box or sphere, xyz} or a list of them.",
    )
    joint: JointConstraints | None = Field(
        default=None,
        description="One joint constraint {joint, position, tolerance_above, tolerance_below} "
        "or a list of them.",
    )

    @model_validator(mode="after")
    def _something(self) -> Self:
        if self.orientation is None and self.position is None and self.joint is None:
            raise spec_error(
                "give at least one of orientation, position or joint constraints", at=None
            )
        return self
