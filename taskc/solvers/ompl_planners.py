"""OMPL geometric planners by name, and their parameters set from a plain mapping."""

from __future__ import annotations

import re
from collections.abc import Mapping
from typing import Any

from ompl import base as ob
from ompl import geometric as og

from taskc.errors import TaskcError, unknown_name
from taskc.spec.ompl_names import MOVEIT_SUFFIX, PLANNER_NAMES

PlannerParam = float | int | bool | str

#: Planners that stop at their first exact solution; the others optimize the
#: path until the timeout, so their result depends on the time budget.
FIRST_SOLUTION_PLANNERS: frozenset[str] = frozenset(
    {"BFMT", "BKPIECE1", "FMT", "KPIECE1", "LBKPIECE1", "PRM", "RRT", "RRTConnect"}
)

#: Planners whose result is not reproducible from the seed alone: PRM grows
#: its roadmap in a background thread.
THREADED_PLANNERS: frozenset[str] = frozenset({"PRM", "PRMstar"})

_NOT_PARAMS = frozenset({"setup", "setName", "setProblemDefinition"})


class PlannerConfigError(TaskcError, ValueError):
    """A planner name or planner parameter is not valid."""


def canonical_planner_name(name: str) -> str:
    """The OMPL class name for ``name``; MoveIt's ``...kConfigDefault`` ids are accepted.

    Raises:
        PlannerConfigError: ``name`` is not a planner of the bindings; the message
            names the closest match or lists the valid names.
    """
    base = name.removesuffix(MOVEIT_SUFFIX)
    if base in PLANNER_NAMES and hasattr(og, base):
        return base
    raise PlannerConfigError(_unknown("planner", name, available_planners()))


def available_planners() -> tuple[str, ...]:
    """The names in :data:`PLANNER_NAMES` that the installed bindings provide."""
    return tuple(n for n in PLANNER_NAMES if hasattr(og, n))


def parameter_names(name: str) -> tuple[str, ...]:
    """The snake_case parameters a planner accepts, derived from its ``set*`` methods."""
    return tuple(sorted(_snake(m[3:]) for m in _setters(name).values()))


def make_planner(name: str, si: Any, params: Mapping[str, PlannerParam] | None = None) -> Any:
    """Allocate planner ``name`` for the space information ``si`` and apply ``params``.

    Args:
        name: A name from :data:`PLANNER_NAMES` (or MoveIt's ``NAMEkConfigDefault``).
        si: The ``ompl.base.SpaceInformation`` to plan in.
        params: Planner parameters by snake_case (``range``, ``goal_bias``) or
            camelCase (``goalBias``) name; each maps to the planner's
            ``set<Name>`` method (matched ignoring case and underscores).

    Returns:
        The ``ompl.base.Planner``.

    Raises:
        PlannerConfigError: Unknown planner or parameter, or a value of the wrong type.
    """
    cls = getattr(og, canonical_planner_name(name))
    setters = _setters(name)
    planner = cls(si)
    for key, value in (params or {}).items():
        setter = setters.get(key.replace("_", "").lower())
        if setter is None:
            raise PlannerConfigError(
                _unknown(f"parameter of planner {cls.__name__}", key, parameter_names(name))
            )
        _apply(getattr(planner, setter), key, value, cls.__name__)
    return planner


def _unknown(kind: str, name: str, choices: tuple[str, ...]) -> str:
    """``taskc.errors.unknown_name``, always followed by the complete list of valid names."""
    message = unknown_name(kind, name, choices).split("; valid: ")[0]
    return f"{message}; valid: {', '.join(sorted(choices))}" if choices else message


def _setters(name: str) -> dict[str, str]:
    cls = getattr(og, canonical_planner_name(name))
    return {m[3:].lower(): m for m in dir(cls) if m.startswith("set") and m not in _NOT_PARAMS}


def _apply(setter: Any, key: str, value: PlannerParam, planner: str) -> None:
    candidates: list[object] = [value]
    if isinstance(value, float) and value.is_integer():
        candidates.append(int(value))
    if isinstance(value, str) and value.lower() in ("true", "false"):
        candidates.append(value.lower() == "true")
    if isinstance(value, int | float) and not isinstance(value, bool):
        candidates.append(float(value))
    error: Exception | None = None
    for candidate in candidates:
        try:
            setter(candidate)
            return
        except (TypeError, ValueError) as exc:
            error = exc
    raise PlannerConfigError(
        f"planner {planner}: invalid value {value!r} for parameter '{key}': {error}"
    )


def _snake(name: str) -> str:
    return re.sub(r"(?<=[a-z0-9])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])", "_", name).lower()


def is_planner_class(obj: object) -> bool:
    """Whether ``obj`` is an OMPL planner class (used to check :data:`PLANNER_NAMES`)."""
    return isinstance(obj, type) and issubclass(obj, ob.Planner)
