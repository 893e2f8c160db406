"""Build solvers from the settings of a task file's ``planners:`` entry.

``make_solver(kind, settings)`` takes the keys the YAML uses (MTC's property
names in snake_case), so ``{ompl: RRTConnect, timeout: 2}`` becomes
``make_solver("ompl", {"ompl": "RRTConnect", "timeout": 2})`` and
``{cartesian: {step_size: 0.005}}`` becomes ``make_solver("cartesian",
{"step_size": 0.005})`` (the nested form is accepted as well). Unknown kinds,
keys and planner names are :class:`~taskc.errors.ConfigError` with the closest
valid name; a solver instance may be shared by every stage that names it.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from taskc.errors import ConfigError, unknown_name
from taskc.solvers.base import Solver
from taskc.solvers.cartesian import CartesianSettings, CartesianSolver
from taskc.solvers.joint_interpolation import JointInterpolationSettings, JointInterpolationSolver
from taskc.solvers.multi import MultiSolver
from taskc.solvers.ompl_planners import PlannerConfigError
from taskc.solvers.sampling import OmplSettings, OmplSolver

SOLVER_KINDS = ("ompl", "cartesian", "joint_interpolation", "multi")
"""The solver kinds, by the YAML key that introduces them."""

#: Settings of every kind (MTC ``PlannerInterface``), YAML key -> settings field.
_COMMON = {
    "timeout": "timeout_s",
    "timeout_s": "timeout_s",
    "max_velocity_scaling_factor": "max_velocity_scaling_factor",
    "max_acceleration_scaling_factor": "max_acceleration_scaling_factor",
    "max_link_step": "max_link_step",
}

#: Accepted for MTC compatibility, only at their "off" value (not implemented).
_UNSUPPORTED_UNLESS_OFF = {
    "max_cartesian_speed": (0, 0.0, None),
    "cartesian_speed_limited_link": (None, ""),
}

#: Accepted and ignored: taskc's goals are exact states (the planner ends on them).
_IGNORED = {"goal_joint_tolerance", "goal_position_tolerance", "goal_orientation_tolerance"}

_OMPL = {
    "ompl": "planner",
    "planner": "planner",
    "params": "planner_params",
    "planner_params": "planner_params",
    "num_planning_attempts": "num_planning_attempts",
    "simplify": "simplify",
    "simplify_timeout": "simplify_timeout_s",
    "simplify_timeout_s": "simplify_timeout_s",
    "resolution": "resolution",
    "max_goal_states": "max_goal_states",
    "ik_attempts": "ik_attempts",
    "ik_timeout": "ik_timeout_s",
    "ik_timeout_s": "ik_timeout_s",
    "constraint_method": "constraint_method",
    "simplifier": "simplifier",
    "shortcut_link_step": "shortcut_link_step",
    "shortcut_attempts": "shortcut_attempts",
    "padding": "padding",
}

_CARTESIAN = {
    "step_size": "step_size",
    "rotation_step": "rotation_step",
    "min_fraction": "min_fraction",
    "ik_frame": "ik_frame",
    "precision": "precision",
    "translational_precision": "translational_precision",
    "rotational_precision": "rotational_precision",
    "max_resolution": "max_resolution",
}

_JOINT_INTERPOLATION = {"max_step": "max_step", "max_effort": "max_effort"}

_PRECISION = {
    "translational": "translational_precision",
    "rotational": "rotational_precision",
    "max_resolution": "max_resolution",
}


def make_solver(
    kind: str, settings: Mapping[str, Any] | None = None, named: Mapping[str, Solver] | None = None
) -> Solver:
    """A solver of ``kind`` configured by ``settings``.

    Args:
        kind: ``ompl``, ``cartesian``, ``joint_interpolation`` or ``multi``.
        settings: The planner's YAML keys (``{kind: {...}}`` is unwrapped).
        named: Solvers already built, by name, for ``multi: [a, b]``.

    Raises:
        ConfigError: Unknown kind, key, planner name or solver name, or an invalid value.
    """
    if kind not in SOLVER_KINDS:
        raise ConfigError(unknown_name("planner kind", kind, SOLVER_KINDS))
    values = dict(settings or {})
    if kind in values and isinstance(values[kind], Mapping) and kind != "ompl":
        nested = dict(values.pop(kind))
        values = {**values, **nested}
    try:
        if kind == "ompl":
            return OmplSolver(OmplSettings(**_fields(kind, values, _OMPL)))
        if kind == "cartesian":
            fields = _fields(kind, values, _CARTESIAN)
            precision = fields.pop("precision", None)
            if precision is not None:
                fields.update(
                    _fields("cartesian precision", dict(precision), _PRECISION, common=False)
                )
            return CartesianSolver(CartesianSettings(**fields))
        if kind == "joint_interpolation":
            return JointInterpolationSolver(
                JointInterpolationSettings(**_fields(kind, values, _JOINT_INTERPOLATION))
            )
        return _multi(values, named or {})
    except PlannerConfigError as exc:
        raise ConfigError(str(exc)) from None
    except (TypeError, ValueError) as exc:
        raise ConfigError(f"{kind} planner: {exc}") from None


def _fields(
    kind: str, values: Mapping[str, Any], specific: Mapping[str, str], *, common: bool = True
) -> dict[str, Any]:
    known = {**(_COMMON if common else {}), **specific}
    fields: dict[str, Any] = {}
    for key, value in values.items():
        if common and key in _IGNORED:
            continue
        if common and key in _UNSUPPORTED_UNLESS_OFF:
            if value not in _UNSUPPORTED_UNLESS_OFF[key]:
                raise ConfigError(f"{kind} planner: '{key}' is not supported yet (leave it unset)")
            continue
        field = known.get(key)
        if field is None:
            choices = [
                *known,
                *(_IGNORED if common else ()),
                *(_UNSUPPORTED_UNLESS_OFF if common else ()),
            ]
            raise ConfigError(unknown_name(f"setting of the {kind} planner", key, choices))
        if value is None and field != "ik_frame":
            continue
        fields[field] = value
    return fields


def _multi(values: Mapping[str, Any], named: Mapping[str, Solver]) -> Solver:
    names = values.get("multi")
    if not isinstance(names, list | tuple) or not names:
        raise ConfigError("multi planner: 'multi' must list the names of planners to try")
    solvers = []
    for name in names:
        if name not in named:
            raise ConfigError(unknown_name("planner", str(name), named))
        solvers.append(named[name])
    rest = {k: v for k, v in values.items() if k != "multi"}
    from taskc.solvers.base import PlannerSettings

    return MultiSolver(solvers, PlannerSettings(**_fields("multi", rest, {})))
