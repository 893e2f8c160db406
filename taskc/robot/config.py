"""The robot config schema: MoveIt-style semantics added to a URDF (``robots/*.yaml``)."""

from __future__ import annotations

from typing import Annotated, Literal, get_args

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
    """A planning group: the union of a chain, joints, links' joints and subgroups (as SRDF)."""

    chain: ChainSpec | None = Field(default=None, description="A base-to-tip kinematic chain.")
    joints: list[Str] | None = Field(default=None, description="An explicit list of joints.")
    links: list[Str] | None = Field(
        default=None, description="Links whose parent joints the group moves (as MoveIt's)."
    )
    subgroups: list[Str] | None = Field(
        default=None, description="The union of other groups, e.g. both arms."
    )

    @model_validator(mode="after")
    def _at_least_one(self) -> GroupSpec:
        if all(getattr(self, k) is None for k in ("chain", "joints", "links", "subgroups")):
            raise ValueError("a group needs 'chain', 'joints', 'links' or 'subgroups'")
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


SrdfPart = Literal[
    "groups", "end_effectors", "named_states", "passive_joints", "disabled_collisions"
]
SRDF_PARTS: tuple[SrdfPart, ...] = get_args(SrdfPart)
"""The parts of an SRDF a robot can take (``from_srdf``)."""


class RobotSources(_Strict):
    """Where a robot's files are: a MoveIt config package, or its URDF, SRDF and limits.

    This is also what a task's ``robot:`` mapping holds. Paths are relative to the
    file that names them.
    """

    moveit_config: Str | None = Field(
        default=None,
        description="A MoveIt config package: config/*.srdf[.xacro], config/*.urdf[.xacro] "
        "and config/joint_limits.yaml are used unless urdf/srdf/joint_limits name others.",
    )
    urdf: FileRef | None = Field(
        default=None, description="The URDF or .urdf.xacro (required without moveit_config)."
    )
    srdf: FileRef | None = Field(
        default=None,
        description="An SRDF (or .srdf.xacro): groups, end effectors, group states, virtual "
        "and passive joints and disabled collisions.",
    )
    from_srdf: list[SrdfPart] = Field(
        default_factory=lambda: list(SRDF_PARTS),
        description="What is taken from the SRDF (default: all of it).",
    )
    joint_limits: Str | None = Field(
        default=None,
        description="MoveIt's joint_limits.yaml: velocity and acceleration limits, and its "
        "scaling factors as the planners' defaults.",
    )
    package_dirs: list[Str] = Field(
        default_factory=list,
        description="Folders where package://NAME/ and $(find NAME) resolve: a folder NAME "
        "in them, or one whose package.xml declares NAME.",
    )
    xacro_args: dict[Str, Str] = Field(
        default_factory=dict, description="Values of the xacro files' xacro:arg (NAME: VALUE)."
    )

    @model_validator(mode="after")
    def _has_urdf(self) -> RobotSources:
        if self.urdf is None and self.moveit_config is None:
            raise ValueError("a robot needs 'moveit_config' or 'urdf'")
        return self


class _Named(_Strict):
    """The name and description of a robot config (listed first in its keys)."""

    name: Str | None = Field(
        default=None,
        description="The robot's name (default: the SRDF's, else the URDF's robot name).",
    )
    description: Str = Field(default="", description="One line shown by `taskc robots`.")


class RobotConfig(RobotSources, _Named):
    """A robot: a URDF plus the planning semantics MoveIt keeps in its SRDF and configs.

    Groups, end effectors and named states add to the SRDF's; an entry of the same
    name replaces the SRDF's.
    """

    groups: dict[Str, GroupSpec] = Field(
        default_factory=dict, description="Planning groups by name (in addition to the SRDF's)."
    )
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
    default_velocity_scaling_factor: Float = Field(
        default=1.0,
        gt=0,
        le=1,
        description="The planners' max_velocity_scaling_factor where a task sets none "
        "(default: joint_limits.yaml's, else 1).",
    )
    default_acceleration_scaling_factor: Float = Field(
        default=1.0,
        gt=0,
        le=1,
        description="The planners' max_acceleration_scaling_factor where a task sets none "
        "(default: joint_limits.yaml's, else 1).",
    )
    passive_joints: list[Str] = Field(
        default_factory=list,
        description="Joints kept in the state but never planned (no group may hold them).",
    )
    disabled_collisions: list[tuple[Str, Str]] = Field(
        default_factory=list, description="Link pairs never checked, in addition to the SRDF's."
    )
