"""Motion stages: ``move_to``, ``move_relative``, ``connect`` and plugin-style ``move_along``."""

from __future__ import annotations

from typing import Annotated, Any, ClassVar, Literal

from annotated_types import Len
from pydantic import Field, field_validator

from taskc.spec.fields import Name, NonNegative, Positive, spec_error
from taskc.spec.geometry import Direction, Distance, Goal, IkFrame, PathConstraints, Transform
from taskc.spec.planners import PlannerRef
from taskc.spec.stages.base import (
    NAME_DESCRIPTION,
    RESTRICT_DESCRIPTION,
    DirectedSpec,
    PropagationDirection,
    PropagatorSpec,
    Role,
    StageSpec,
)

MOTION_TIMEOUT = 1.0
"""MTC's default ``timeout`` (s) of MoveTo, MoveRelative and Connect (and move_along)."""

PLANNER_DESCRIPTION = "The planner: a name from 'planners:' or an inline definition."
GROUP_DESCRIPTION = "The planning group that moves (inherited if not set)."
IK_FRAME_DESCRIPTION = (
    "The frame moved to the target: a link or {link, xyz, rpy} (default: the group's tip)."
)
CONSTRAINTS_DESCRIPTION = "Constraints held along the motion (inherited if not set)."


class MoveToSpec(DirectedSpec):
    """Plans from the incoming state to a goal: a named state, joint values or a pose (MTC MoveTo).

    Backward, it plans from the outgoing state towards the goal and reverses the
    trajectory. Default cost: path_length.
    """

    TYPE: ClassVar[str] = "move_to"
    ROLE: ClassVar[Role] = "propagator"
    ENGINE: ClassVar[str | None] = "taskc.stages.move_to:MoveTo"
    name: Name = Field(alias="move_to", description=NAME_DESCRIPTION)
    timeout: Positive | None = Field(
        default=MOTION_TIMEOUT, description="Planning time limit in s."
    )
    planner: PlannerRef = Field(description=PLANNER_DESCRIPTION)
    group: Name | None = Field(default=None, description=GROUP_DESCRIPTION)
    goal: Goal = Field(
        description="A named state, {joints: {name: value}}, or a pose {frame, xyz, rpy} of "
        "the ik_frame (without rpy/quat: a point, keeping the orientation)."
    )
    ik_frame: IkFrame | None = Field(default=None, description=IK_FRAME_DESCRIPTION)
    path_constraints: PathConstraints | None = Field(
        default=None, description=CONSTRAINTS_DESCRIPTION
    )


class MoveRelativeSpec(PropagatorSpec):
    """Moves the ik_frame along a direction, or the joints by deltas (MTC MoveRelative).

    ``distance: [min, max]`` scales the direction to max and accepts any reached
    distance of at least min (partial motion); a single number must be reached
    fully; without ``distance`` the direction vector itself is the motion. Pure
    rotations measure the distance in rad. Default cost: path_length.
    """

    TYPE: ClassVar[str] = "move_relative"
    ROLE: ClassVar[Role] = "propagator"
    ENGINE: ClassVar[str | None] = "taskc.stages.move_relative:MoveRelative"
    name: Name = Field(alias="move_relative", description=NAME_DESCRIPTION)
    timeout: Positive | None = Field(
        default=MOTION_TIMEOUT, description="Planning time limit in s."
    )
    planner: PlannerRef = Field(description=PLANNER_DESCRIPTION)
    group: Name | None = Field(default=None, description=GROUP_DESCRIPTION)
    ik_frame: IkFrame | None = Field(default=None, description=IK_FRAME_DESCRIPTION)
    direction: Direction = Field(
        description="The motion: {frame, linear: [x, y, z]} (m), {frame, angular: [x, y, z]} "
        "(rad), both (a twist), or {joints: {name: delta}}."
    )
    distance: Distance | None = Field(
        default=None,
        description="d (move exactly d) or [min, max] in m (rad for rotations); MTC "
        "min_distance/max_distance. Default: the direction vector as given.",
    )
    path_constraints: PathConstraints | None = Field(
        default=None, description=CONSTRAINTS_DESCRIPTION
    )
    propagate: PropagationDirection | None = Field(
        default=None, description=RESTRICT_DESCRIPTION + " (here 'direction' is the motion)."
    )

    @field_validator("direction", mode="before")
    @classmethod
    def _not_a_propagation(cls, value: Any) -> Any:
        if value in ("forward", "backward"):
            raise spec_error(
                "the 'direction' of move_relative is the motion, e.g. {frame: world, linear: "
                f"[0, 0, 1]}}; to restrict propagation write 'propagate: {value}'"
            )
        return value

    @property
    def restricted_direction(self) -> PropagationDirection | None:
        """The propagation direction the user imposed (``propagate:``), or None."""
        return self.propagate


class ConnectSpec(StageSpec):
    """Connects the states of its neighbours by planning each group in turn (MTC Connect).

    The role is ``connect``: it reads both sides. Default cost: path_length.
    """

    TYPE: ClassVar[str] = "connect"
    ROLE: ClassVar[Role] = "connect"
    ENGINE: ClassVar[str | None] = "taskc.stages.connect:Connect"
    name: Name = Field(alias="connect", description=NAME_DESCRIPTION)
    timeout: Positive | None = Field(
        default=MOTION_TIMEOUT, description="Planning time limit in s."
    )
    planners: Annotated[dict[Name, PlannerRef], Len(1)] = Field(
        description="Planner per group, planned in this order: {panda_arm: sampling, hand: ...}."
    )
    merge_mode: Literal["sequential", "waypoints"] = Field(
        default="waypoints",
        description="waypoints: merge the groups' trajectories into one; sequential: keep one "
        "sub-trajectory per group.",
    )
    max_distance: NonNegative = Field(
        default=1e-2,
        description="Largest joint distance allowed between a trajectory's end and its goal.",
    )
    path_constraints: PathConstraints | None = Field(
        default=None, description=CONSTRAINTS_DESCRIPTION
    )


class MoveAlongSpec(DirectedSpec):
    """Moves the ik_frame through waypoints given relative to an object (the pouring motion).

    A user-style stage (shipped as the documented plugin example): each waypoint
    is a transform in ``frame``, reached in turn with the planner (Cartesian).
    """

    TYPE: ClassVar[str] = "move_along"
    ROLE: ClassVar[Role] = "propagator"
    ENGINE: ClassVar[str | None] = "taskc.stages.move_along:MoveAlong"
    name: Name = Field(alias="move_along", description=NAME_DESCRIPTION)
    timeout: Positive | None = Field(
        default=MOTION_TIMEOUT, description="Planning time limit in s."
    )
    planner: PlannerRef = Field(description=PLANNER_DESCRIPTION)
    group: Name | None = Field(default=None, description=GROUP_DESCRIPTION)
    ik_frame: IkFrame | None = Field(
        default=None,
        description="The frame that follows the waypoints, e.g. {link: bottle, xyz: [0, 0, 0.1]}.",
    )
    frame: Name = Field(description="The object or frame the waypoints are relative to.")
    waypoints: Annotated[tuple[Transform, ...], Len(1)] = Field(
        description="Poses {xyz, rpy} of the ik_frame in 'frame', in order."
    )
    path_constraints: PathConstraints | None = Field(
        default=None, description=CONSTRAINTS_DESCRIPTION
    )
