"""MTC's pick-and-place templates: ``pick``, ``place``, ``simple_grasp`` and ``simple_ungrasp``."""

from __future__ import annotations

from typing import ClassVar

from pydantic import Field

from taskc.spec.fields import Name, Positive, PositiveInt, SpecModel
from taskc.spec.geometry import Direction, Distance, IkFrame
from taskc.spec.planners import PlannerRef
from taskc.spec.stages.base import NAME_DESCRIPTION, Role, WrapperSpec


class Motion(SpecModel):
    """A Cartesian motion of a template: a direction and a distance (MTC setApproachMotion...)."""

    direction: Direction = Field(
        description="{frame, linear: [x, y, z]}, a twist, or {joints: {name: delta}}."
    )
    distance: Distance | None = Field(
        default=None, description="d or [min, max] in m (default: the direction vector)."
    )


class PickPlaceSpec(WrapperSpec):
    """Common keys of pick and place: the end effector, the object, the Cartesian motions."""

    eef: Name | None = Field(default=None, description="The end effector (inherited if not set).")
    object: Name | None = Field(
        default=None, description="The object picked or placed (inherited if not set)."
    )
    eef_frame: IkFrame | None = Field(
        default=None,
        description="The frame the Cartesian motions move (default: the eef's parent link).",
    )
    planner: PlannerRef | None = Field(
        default=None,
        description="Planner of the Cartesian motions (default: a cartesian planner with "
        "default parameters).",
    )


class PickSpec(PickPlaceSpec):
    """Approach, grasp (the child stage, typically simple_grasp), lift (MTC Pick)."""

    TYPE: ClassVar[str] = "pick"
    ROLE: ClassVar[Role] = "container-serial"
    ENGINE: ClassVar[str | None] = "taskc.stages.pick:Pick"
    name: Name = Field(alias="pick", description=NAME_DESCRIPTION)
    approach_motion: Motion = Field(description="The approach before grasping (planned backward).")
    lift_motion: Motion = Field(description="The lift after grasping.")


class PlaceSpec(PickPlaceSpec):
    """Lower, ungrasp (the child stage, typically simple_ungrasp), retract (MTC Place)."""

    TYPE: ClassVar[str] = "place"
    ROLE: ClassVar[Role] = "container-serial"
    ENGINE: ClassVar[str | None] = "taskc.stages.pick:Place"
    name: Name = Field(alias="place", description=NAME_DESCRIPTION)
    place_motion: Motion = Field(description="The motion that sets the object down.")
    retract_motion: Motion = Field(description="The retreat after releasing.")


class SimpleGraspBaseSpec(WrapperSpec):
    """Common keys of simple_grasp and simple_ungrasp; the child is the pose generator."""

    eef: Name | None = Field(default=None, description="The end effector (inherited if not set).")
    object: Name | None = Field(default=None, description="The object (inherited if not set).")
    ik_frame: IkFrame | None = Field(
        default=None, description="The frame placed at the grasp pose (inherited if not set)."
    )
    max_ik_solutions: PositiveInt | None = Field(
        default=None, description="Most IK solutions per grasp pose (inherited if not set)."
    )
    timeout: Positive | None = Field(default=None, description="IK time limit in s.")
    planner: PlannerRef | None = Field(
        default=None,
        description="Planner of the gripper motion (default: joint interpolation).",
    )


class SimpleGraspSpec(SimpleGraspBaseSpec):
    """IK of the grasp poses, allow contact, close the gripper, attach (MTC SimpleGrasp)."""

    TYPE: ClassVar[str] = "simple_grasp"
    ROLE: ClassVar[Role] = "container-serial"
    ENGINE: ClassVar[str | None] = "taskc.stages.simple_grasp:SimpleGrasp"
    name: Name = Field(alias="simple_grasp", description=NAME_DESCRIPTION)


class SimpleUngraspSpec(SimpleGraspBaseSpec):
    """IK of the place poses, detach, open the gripper, forbid contact (MTC SimpleUnGrasp)."""

    TYPE: ClassVar[str] = "simple_ungrasp"
    ROLE: ClassVar[Role] = "container-serial"
    ENGINE: ClassVar[str | None] = "taskc.stages.simple_grasp:SimpleUnGrasp"
    name: Name = Field(alias="simple_ungrasp", description=NAME_DESCRIPTION)
