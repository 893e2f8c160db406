"""The robot config schema: MoveIt-style semantics added to a URDF (``robots/*.yaml``)."""

from __future__ import annotations

from typing import Annotated

from pydantic import AllowInfNan, BaseModel, ConfigDict, Field, Strict, model_validator

Str = Annotated[str, Strict()]
"""A string as written: ``on`` or ``no`` stay strings, a number is not turned into one."""

Float = Annotated[float, Strict(), AllowInfNan(False)]
"""A finite number (an integer is accepted); ``'1e-3'`` in quotes is not a number."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class PackageFile(_Strict):
    """A file inside an installed data package, e.g. example-robot-data."""

    package: Str = Field(description="Package name; 'example-robot-data' is the one known today.")
    path: Str = Field(description="Path of the file inside the package's data folder.")


FileRef = Annotated[
    Str | PackageFile,
    Field(description="A path relative to the config file, or {package, path}."),
]


class ChainSpec(_Strict):
    """A serial chain: every active joint on the path from ``base`` to ``tip``."""

    base: Str = Field(description="The chain's base link.")
    tip: Str = Field(description="The chain's tip link (must be a descendant of base).")


class GroupSpec(_Strict):
    """A planning group: exactly one of ``chain``, ``joints`` or ``subgroups``."""

    chain: ChainSpec | None = Field(default=None, description="A base-to-tip kinematic chain.")
    joints: list[Str] | None = Field(default=None, description="An explicit list of joints.")
    subgroups: list[Str] | None = Field(
        default=None, description="The union of other groups, e.g. both arms."
    )

    @model_validator(mode="after")
    def _exactly_one(self) -> GroupSpec:
        given = [k for k in ("chain", "joints", "subgroups") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(
                "a group needs exactly one of 'chain', 'joints' or 'subgroups'"
                + (f" (got {', '.join(given)})" if given else "")
            )
        return self


class EndEffectorSpec(_Strict):
    """An end effector: a group (the hand) mounted on a link of another group."""

    group: Str = Field(description="The end effector's own group (e.g. the fingers).")
    parent_link: Str = Field(description="The link the end effector is mounted on.")
    parent_group: Str | None = Field(
        default=None, description="The group that moves the parent link (e.g. the arm)."
    )


class ToolFrameSpec(_Strict):
    """A named frame fixed to a link, e.g. a tool centre point."""

    parent: Str = Field(description="The link (or earlier tool frame) the frame is fixed to.")
    xyz: tuple[Float, Float, Float] = Field(default=(0.0, 0.0, 0.0), description="Offset, m.")
    rpy: tuple[Float, Float, Float] = Field(
        default=(0.0, 0.0, 0.0), description="Rotation, rad (roll, pitch, yaw; URDF convention)."
    )


class RobotConfig(_Strict):
    """A robot: a URDF plus the planning semantics MoveIt keeps in its SRDF and configs."""

    name: Str = Field(description="The robot's name (the file stem for bundled robots).")
    description: Str = Field(default="", description="One line shown by `taskc robots`.")
    urdf: FileRef = Field(description="The URDF; package:// mesh paths resolve without ROS.")
    srdf: FileRef | None = Field(
        default=None, description="An SRDF whose disable_collisions and passive joints are used."
    )
    groups: dict[Str, GroupSpec] = Field(description="Planning groups by name.")
    end_effectors: dict[Str, EndEffectorSpec] = Field(
        default_factory=dict, description="End effectors by name."
    )
    named_states: dict[Str, dict[Str, dict[Str, Float]]] = Field(
        default_factory=dict,
        description="Per group: state name -> {joint: value}; every joint of the group is set.",
    )
    tool_frames: dict[Str, ToolFrameSpec] = Field(
        default_factory=dict, description="Extra frames fixed to links, by name."
    )
    acceleration_limits: dict[Str, Float] = Field(
        default_factory=dict, description="Per joint, rad/s² (m/s² for prismatic joints)."
    )
    default_acceleration_limit: Float | None = Field(
        default=None, gt=0, description="For joints not in acceleration_limits; else all needed."
    )
    velocity_limits: dict[Str, Float] = Field(
        default_factory=dict, description="Per joint overrides of the URDF's velocity limits."
    )
    passive_joints: list[Str] = Field(
        default_factory=list,
        description="Joints kept in the state but never planned (no group may hold them).",
    )
    disabled_collisions: list[tuple[Str, Str]] = Field(
        default_factory=list, description="Link pairs never checked, in addition to the SRDF's."
    )
