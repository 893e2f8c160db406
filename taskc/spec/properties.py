"""Inheritable stage properties: the ``properties:`` of the task and of containers."""

from __future__ import annotations

from pydantic import Field

from taskc.spec.fields import Name, PositiveInt, SpecModel
from taskc.spec.geometry import IkFrame, PathConstraints, RobotState


class PropertiesSpec(SpecModel):
    """Properties inherited by the stages below that read them (MTC configureInitFrom(PARENT)).

    A stage's own key wins over an inherited value; the closest container wins
    over the task.
    """

    group: Name | None = Field(default=None, description="The planning group, e.g. panda_arm.")
    eef: Name | None = Field(default=None, description="The end effector, e.g. hand.")
    ik_frame: IkFrame | None = Field(
        default=None,
        description="The frame moved to targets: a link, or {link, xyz, rpy} (default: the "
        "end effector's parent link or the group's tip).",
    )
    object: Name | None = Field(default=None, description="The scene object being manipulated.")
    pregrasp: RobotState | None = Field(
        default=None, description="The end effector's state before grasping, e.g. open."
    )
    grasp: RobotState | None = Field(
        default=None, description="The end effector's state when grasping, e.g. close."
    )
    max_ik_solutions: PositiveInt | None = Field(
        default=None, description="Most IK solutions per target pose (default: compute_ik's)."
    )
    path_constraints: PathConstraints | None = Field(
        default=None, description="Constraints held along motions, e.g. keep an object upright."
    )


INHERITABLE = tuple(PropertiesSpec.model_fields)
"""The names of the inheritable properties."""
