"""Motion solvers behind one interface: OMPL sampling, Cartesian paths, joint interpolation.

Names load on first use, so that importing the package stays light (OMPL, for
one, is imported only with the sampling-based solver).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from taskc.solvers.base import (
        PlannerSettings,
        Solver,
        SolverMarker,
        SolverResult,
        expand_positions,
    )
    from taskc.solvers.cartesian import CartesianSettings, CartesianSolver
    from taskc.solvers.constraints import OrientationConstraint, OrientationTolerances
    from taskc.solvers.dense_check import DenseCheck, check_states, check_trajectory
    from taskc.solvers.factory import SOLVER_KINDS, make_solver
    from taskc.solvers.joint_interpolation import (
        JointInterpolationSettings,
        JointInterpolationSolver,
    )
    from taskc.solvers.multi import MultiSolver
    from taskc.solvers.sampling import OmplSettings, OmplSolver

_WHERE = {
    "Solver": "taskc.solvers.base",
    "SolverResult": "taskc.solvers.base",
    "SolverMarker": "taskc.solvers.base",
    "PlannerSettings": "taskc.solvers.base",
    "expand_positions": "taskc.solvers.base",
    "OmplSolver": "taskc.solvers.sampling",
    "OmplSettings": "taskc.solvers.sampling",
    "CartesianSolver": "taskc.solvers.cartesian",
    "CartesianSettings": "taskc.solvers.cartesian",
    "JointInterpolationSolver": "taskc.solvers.joint_interpolation",
    "JointInterpolationSettings": "taskc.solvers.joint_interpolation",
    "MultiSolver": "taskc.solvers.multi",
    "OrientationConstraint": "taskc.solvers.constraints",
    "OrientationTolerances": "taskc.solvers.constraints",
    "make_solver": "taskc.solvers.factory",
    "SOLVER_KINDS": "taskc.solvers.factory",
    "DenseCheck": "taskc.solvers.dense_check",
    "check_states": "taskc.solvers.dense_check",
    "check_trajectory": "taskc.solvers.dense_check",
}

__all__ = [
    "SOLVER_KINDS",
    "CartesianSettings",
    "CartesianSolver",
    "DenseCheck",
    "JointInterpolationSettings",
    "JointInterpolationSolver",
    "MultiSolver",
    "OmplSettings",
    "OmplSolver",
    "OrientationConstraint",
    "OrientationTolerances",
    "PlannerSettings",
    "Solver",
    "SolverMarker",
    "SolverResult",
    "check_states",
    "check_trajectory",
    "expand_positions",
    "make_solver",
]


def __getattr__(name: str) -> Any:
    module = _WHERE.get(name)
    if module is None:
        raise AttributeError(f"module 'taskc.solvers' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value
