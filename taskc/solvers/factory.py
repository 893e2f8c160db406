"""Build solvers from planner specs: the models of :mod:`taskc.spec.planners` are the one schema.

The compiler hands :func:`solver_from_spec` the validated spec of a ``planners:``
entry (or of a stage's inline planner). :func:`make_solver` is the same for
Python callers with plain YAML-style settings: ``make_solver("ompl", {"ompl":
"RRTConnect", "timeout": 2})``, ``make_solver("cartesian", {"step_size":
0.005})`` (the nested ``{cartesian: {...}}`` form is accepted as well); it
validates them against the same spec models, so a key a task file may not
write cannot be given here either. Unknown kinds, keys and planner names are
:class:`~taskc.errors.ConfigError` with the closest valid name; a solver
instance may be shared by every stage that names it.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from pydantic import ValidationError

from taskc.errors import ConfigError, unknown_name
from taskc.solvers.base import PlannerSettings, Solver
from taskc.solvers.cartesian import CartesianSettings, CartesianSolver
from taskc.solvers.joint_interpolation import JointInterpolationSettings, JointInterpolationSolver
from taskc.solvers.multi import MultiSolver
from taskc.solvers.ompl_planners import PlannerConfigError
from taskc.solvers.sampling import OmplSettings, OmplSolver
from taskc.spec.diagnostics import from_validation_error
from taskc.spec.planners import (
    OMPL_DEFAULT,
    PLANNER_KINDS,
    CartesianPlanner,
    JointInterpolationPlanner,
    MultiPlanner,
    OmplPlanner,
    PlannerCommon,
)
from taskc.spec.source import SourceMap

SOLVER_KINDS = tuple(PLANNER_KINDS)
"""The solver kinds, by the YAML key that introduces them."""

PlannerModel = OmplPlanner | CartesianPlanner | JointInterpolationPlanner | MultiPlanner
"""A validated planner definition (one of :data:`taskc.spec.planners.PLANNER_KINDS`)."""


def _common(kind: str, spec: PlannerCommon) -> dict[str, Any]:
    """The settings every solver has, from the keys every planner takes."""
    if spec.max_cartesian_speed:
        raise ConfigError(
            f"{kind} planner: 'max_cartesian_speed' is not supported yet (leave it unset)"
        )
    # goal_*_tolerance are accepted and ignored: taskc's goals are exact states.
    return {
        "timeout_s": spec.timeout,
        "max_velocity_scaling_factor": spec.max_velocity_scaling_factor,
        "max_acceleration_scaling_factor": spec.max_acceleration_scaling_factor,
    }


def solver_from_spec(spec: PlannerModel, named: Mapping[str, Solver] | None = None) -> Solver:
    """The solver of a validated planner definition.

    Args:
        spec: The planner's spec model.
        named: Solvers already built, by name, for ``multi: [a, b]``.

    Raises:
        ConfigError: An unknown OMPL planner or parameter, an unknown name in
            ``multi``, or a setting that is not supported.
    """
    try:
        if isinstance(spec, OmplPlanner):
            return OmplSolver(
                OmplSettings(
                    planner=spec.ompl,
                    planner_params=dict(spec.params),
                    simplify=spec.simplify,
                    num_planning_attempts=spec.num_planning_attempts,
                    **_common("ompl", spec),
                )
            )
        if isinstance(spec, CartesianPlanner):
            params = spec.cartesian
            return CartesianSolver(
                CartesianSettings(
                    step_size=params.step_size,
                    translational_precision=params.precision.translational,
                    rotational_precision=params.precision.rotational,
                    max_resolution=params.precision.max_resolution,
                    min_fraction=params.min_fraction,
                    **_common("cartesian", params),
                )
            )
        if isinstance(spec, JointInterpolationPlanner):
            params_ji = spec.joint_interpolation
            return JointInterpolationSolver(
                JointInterpolationSettings(
                    max_step=params_ji.max_step,
                    max_effort=params_ji.max_effort,
                    **_common("joint_interpolation", params_ji),
                )
            )
        return _multi(spec, named or {})
    except PlannerConfigError as exc:
        raise ConfigError(str(exc)) from None


def _multi(spec: MultiPlanner, named: Mapping[str, Solver]) -> Solver:
    solvers = []
    for name in spec.multi:
        if name not in named:
            raise ConfigError(unknown_name("planner", name, named))
        solvers.append(named[name])
    return MultiSolver(solvers, PlannerSettings())


def make_solver(
    kind: str, settings: Mapping[str, Any] | None = None, named: Mapping[str, Solver] | None = None
) -> Solver:
    """A solver of ``kind`` configured by YAML-style ``settings`` (validated like a task file).

    Args:
        kind: ``ompl``, ``cartesian``, ``joint_interpolation`` or ``multi``.
        settings: The planner's YAML keys (``{kind: {...}}`` is unwrapped).
        named: Solvers already built, by name, for ``multi: [a, b]``.

    Raises:
        ConfigError: Unknown kind, key, planner name or solver name, or an invalid value.
    """
    if kind not in PLANNER_KINDS:
        raise ConfigError(unknown_name("planner kind", kind, SOLVER_KINDS))
    values = dict(settings or {})
    data: dict[str, Any]
    if kind == "ompl":
        data = {"ompl": OMPL_DEFAULT, **values}
    elif kind == "multi" or isinstance(values.get(kind), Mapping):
        data = values
    else:
        data = {kind: values}
    model = PLANNER_KINDS[kind]
    try:
        spec = model.model_validate(data)
    except ValidationError as error:
        found = from_validation_error(error, SourceMap("<python>"), model)
        raise ConfigError(
            "; ".join(
                f"{kind} planner: {d.path.removeprefix(kind + '.')}: {d.message}" for d in found
            )
        ) from None
    assert isinstance(spec, PlannerModel)
    return solver_from_spec(spec, named)
