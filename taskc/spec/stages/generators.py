"""Pose generators (MTC MonitoringGenerators): ``generate_pose``, grasp, place and random poses."""

from __future__ import annotations

from typing import Annotated, ClassVar, Literal

from annotated_types import Len
from pydantic import Field, field_validator

from taskc.spec.fields import (
    Bool,
    Name,
    Number,
    Positive,
    PositiveInt,
    SpecModel,
    Vec3,
    norm,
    spec_error,
)
from taskc.spec.geometry import Pose, RobotState
from taskc.spec.stages.base import NAME_DESCRIPTION, Role, StageSpec

MONITOR_DESCRIPTION = (
    "The monitored stage whose solutions trigger this generator: its path from the "
    "task's root, e.g. 'open hand' or 'pick object/close hand' (MTC findChild)."
)


class MonitoringGeneratorSpec(StageSpec):
    """A generator that spawns states for each solution of a monitored stage."""

    monitor: Name = Field(description=MONITOR_DESCRIPTION)


class GeneratePoseSpec(MonitoringGeneratorSpec):
    """Spawns one target pose per monitored solution (MTC GeneratePose); wrap it in compute_ik."""

    TYPE: ClassVar[str] = "generate_pose"
    ROLE: ClassVar[Role] = "generator"
    ENGINE: ClassVar[str | None] = "taskc.stages.generate_pose:GeneratePose"
    name: Name = Field(alias="generate_pose", description=NAME_DESCRIPTION)
    pose: Pose = Field(description="The target pose {frame, xyz, rpy}.")


class GenerateGraspPoseSpec(MonitoringGeneratorSpec):
    """Spawns grasp poses about the object every angle_delta, with the eef at pregrasp.

    ``⌈2π / angle_delta⌉`` candidates (MTC GenerateGraspPose); each carries the
    properties target_pose, pregrasp and grasp.
    """

    TYPE: ClassVar[str] = "generate_grasp_pose"
    ROLE: ClassVar[Role] = "generator"
    ENGINE: ClassVar[str | None] = "taskc.stages.generate_grasp_pose:GenerateGraspPose"
    name: Name = Field(alias="generate_grasp_pose", description=NAME_DESCRIPTION)
    eef: Name | None = Field(default=None, description="The end effector (inherited if not set).")
    object: Name | None = Field(
        default=None, description="The object to grasp (inherited if not set)."
    )
    angle_delta: Number = Field(
        default=0.1, description="Angle between candidate grasps in rad (non-zero)."
    )
    rotation_axis: Vec3 = Field(
        default=(0.0, 0.0, 1.0), description="Axis of the object frame the grasps rotate about."
    )
    pregrasp: RobotState | None = Field(
        default=None, description="The eef state before grasping, e.g. open (inherited if not set)."
    )
    grasp: RobotState | None = Field(
        default=None, description="The eef state when grasping, e.g. close (inherited if not set)."
    )

    @field_validator("angle_delta")
    @classmethod
    def _nonzero_angle(cls, value: float) -> float:
        if value == 0.0:
            raise spec_error("angle_delta must be non-zero")
        return value

    @field_validator("rotation_axis")
    @classmethod
    def _nonzero_axis(cls, value: tuple[float, ...]) -> tuple[float, ...]:
        if norm(value) == 0.0:
            raise spec_error("rotation_axis must not be zero")
        return value


class GeneratePlacePoseSpec(MonitoringGeneratorSpec):
    """Spawns place poses of the attached object about the world z axis (MTC GeneratePlacePose).

    Cylinders and spheres: 10 rotations; square boxes 4, other boxes 2; twice as
    many with allow_z_flip.
    """

    TYPE: ClassVar[str] = "generate_place_pose"
    ROLE: ClassVar[Role] = "generator"
    ENGINE: ClassVar[str | None] = "taskc.stages.generate_place_pose:GeneratePlacePose"
    name: Name = Field(alias="generate_place_pose", description=NAME_DESCRIPTION)
    object: Name | None = Field(
        default=None, description="The attached object to place (inherited if not set)."
    )
    pose: Pose = Field(description="Where the object is placed {frame, xyz, rpy}.")
    allow_z_flip: Bool = Field(
        default=False, description="Also try the object flipped upside down."
    )


class PoseSampler(SpecModel):
    """Random offsets along one dimension of the seed pose (MTC sampleDimension)."""

    dimension: Literal["x", "y", "z", "roll", "pitch", "yaw"] = Field(
        description="The local axis translated along (x, y, z) or rotated about (roll, pitch, yaw)."
    )
    width: Positive = Field(
        description="Uniform: the interval's width; normal: the standard deviation (m or rad)."
    )
    distribution: Literal["uniform", "normal"] = Field(
        default="uniform", description="The distribution the offsets are drawn from."
    )


class GenerateRandomPoseSpec(MonitoringGeneratorSpec):
    """Spawns the seed pose, then random samples around it (MTC GenerateRandomPose)."""

    TYPE: ClassVar[str] = "generate_random_pose"
    ROLE: ClassVar[Role] = "generator"
    ENGINE: ClassVar[str | None] = "taskc.stages.generate_random_pose:GenerateRandomPose"
    name: Name = Field(alias="generate_random_pose", description=NAME_DESCRIPTION)
    timeout: Positive | None = Field(default=1.0, description="Sampling time limit in s.")
    pose: Pose = Field(description="The seed pose {frame, xyz, rpy}.")
    max_solutions: PositiveInt = Field(
        default=20, description="Most poses spawned per monitored solution."
    )
    sample: Annotated[tuple[PoseSampler, ...], Len(1)] = Field(
        description="The dimensions sampled, applied in order: [{dimension: x, width: 0.1}]."
    )
