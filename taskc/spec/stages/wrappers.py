"""Wrappers of one child stage: compute_ik, predicate_filter, pass_through, limit_solutions."""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any, ClassVar

from pydantic import Field, field_validator

from taskc.errors import closest
from taskc.spec.fields import Bool, Name, NonNegative, Positive, PositiveInt, spec_error
from taskc.spec.geometry import IkFrame, PathConstraints, Pose, RobotState
from taskc.spec.stages.base import NAME_DESCRIPTION, Role, WrapperSpec


class ComputeIKSpec(WrapperSpec):
    """Solves IK for every target pose its child generator spawns (MTC ComputeIK).

    The first IK seed is the incoming state, later seeds are random; joints whose
    limits span more than a full turn (the UR arms' ±2π) are moved by whole turns
    to the value nearest the seed state, then solutions closer than
    min_solution_distance to an earlier one are dropped. Cost: the child's cost
    plus the joint distance to default_pose (or the seed state).
    """

    TYPE: ClassVar[str] = "compute_ik"
    ROLE: ClassVar[Role] = "wrapper"
    ENGINE: ClassVar[str | None] = "taskc.stages.compute_ik:ComputeIK"
    name: Name = Field(alias="compute_ik", description=NAME_DESCRIPTION)
    INHERITED_DEFAULTS: ClassVar[Mapping[str, Any]] = {"max_ik_solutions": 1}
    timeout: Positive | None = Field(
        default=1.0,
        description="Safety-net time limit in s per target. The search stops "
        "after max_ik_attempts; hitting this limit first makes results machine-dependent.",
    )
    max_ik_attempts: PositiveInt = Field(
        default=64,
        description="IK attempts per target, the seed state included: bounds the search "
        "so that the same seed gives the same solutions.",
    )
    eef: Name | None = Field(default=None, description="The end effector (inherited if not set).")
    group: Name | None = Field(
        default=None,
        description="The group solved for (default: the eef's parent group; inherited if not set).",
    )
    ik_frame: IkFrame | None = Field(
        default=None,
        description="The frame placed at the target: a link or {link, xyz, rpy} (default: "
        "the eef's parent link or the group's tip).",
    )
    max_ik_solutions: PositiveInt | None = Field(
        default=None, description="Most IK solutions per target (inherited if not set)."
    )
    min_solution_distance: NonNegative = Field(
        default=0.1, description="Smallest joint distance between two solutions kept (rad)."
    )
    ignore_collisions: Bool = Field(default=False, description="Accept solutions in collision.")
    default_pose: RobotState | None = Field(
        default=None,
        description="The state solution costs are measured against (default: the seed state).",
    )
    constraints: PathConstraints | None = Field(
        default=None, description="Constraints every IK solution must satisfy."
    )
    target_pose: Pose | None = Field(
        default=None,
        description="A fixed target pose (default: the target_pose the child spawns).",
    )


BUILTIN_PREDICATES = {
    "object_not_attached": "fails when 'object' is already attached to the robot",
    "object_attached": "fails unless 'object' is attached to the robot",
}
"""Named predicates of ``predicate_filter`` and what they do."""

_CALLABLE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*:[A-Za-z_][A-Za-z0-9_]*")


def predicate_module(predicate: str) -> str | None:
    """The module a ``predicate:`` names (``module:function``), or None for a built-in one."""
    module, sep, _ = predicate.partition(":")
    return module if sep else None


class PredicateFilterSpec(WrapperSpec):
    """Lets through only the child's solutions that satisfy a predicate (MTC PredicateFilter).

    Rejected solutions become failures (infinite cost) with the predicate's comment.
    """

    TYPE: ClassVar[str] = "predicate_filter"
    ROLE: ClassVar[Role] = "wrapper"
    ENGINE: ClassVar[str | None] = "taskc.stages.predicate_filter:PredicateFilter"
    name: Name = Field(alias="predicate_filter", description=NAME_DESCRIPTION)
    predicate: Name = Field(
        description="A built-in predicate (object_not_attached, object_attached) or a "
        "Python callable 'module:function' taking (solution) and returning (ok, comment)."
    )
    object: Name | None = Field(
        default=None, description="The object built-in predicates test (inherited if not set)."
    )
    ignore_filter: Bool = Field(default=False, description="Let every solution through.")

    @field_validator("predicate")
    @classmethod
    def _known(cls, value: str) -> str:
        if value in BUILTIN_PREDICATES or _CALLABLE.fullmatch(value):
            return value
        guess = closest(value, BUILTIN_PREDICATES)
        hint = f" (did you mean '{guess}'?)" if guess else ""
        raise spec_error(
            f"unknown predicate '{value}'{hint}; use one of "
            f"{', '.join(BUILTIN_PREDICATES)} or 'module:function'"
        )


class PassThroughSpec(WrapperSpec):
    """Passes the child's solutions on; its ``cost`` can re-cost them (MTC PassThrough)."""

    TYPE: ClassVar[str] = "pass_through"
    ROLE: ClassVar[Role] = "wrapper"
    ENGINE: ClassVar[str | None] = "taskc.stages.pass_through:PassThrough"
    name: Name = Field(alias="pass_through", description=NAME_DESCRIPTION)


class LimitSolutionsSpec(WrapperSpec):
    """Passes on only the best max_solutions of the child's solutions (MTC LimitSolutions)."""

    TYPE: ClassVar[str] = "limit_solutions"
    ROLE: ClassVar[Role] = "wrapper"
    ENGINE: ClassVar[str | None] = "taskc.core.limit:LimitSolutions"
    name: Name = Field(alias="limit_solutions", description=NAME_DESCRIPTION)
    max_solutions: PositiveInt = Field(description="How many solutions are passed on.")
