"""Equality path constraints for OMPL's projection-based constrained planning."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from ompl import base as ob

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class PathConstraint:
    """A constraint ``function(q) == 0`` that every configuration of a path keeps.

    Robot-agnostic: "keep the bottle upright" becomes, for example, the x and y
    components of a link's z axis in the world frame (co-dimension 2), with the
    Jacobian from the robot's kinematics. The planner projects every sample and
    every interpolated state onto the manifold (OMPL's ``ProjectedStateSpace``,
    Kingston et al., "Exploring implicit spaces for constrained sampling-based
    planning", IJRR 2019).

    Attributes:
        function: The residual at ``q``, shape ``(codim,)``.
        jacobian: The residual's Jacobian at ``q``, shape ``(codim, dof)``.
        codim: Number of residual components (co-dimension of the manifold).
        tolerance: Largest residual norm accepted as "on the manifold".
        delta: Step (joint-space distance) between the states that the
            constrained motion check projects and validates; None uses the
            motion-check step of the unconstrained planner (``resolution`` ×
            the joint box's diagonal), capped at OMPL's default 0.05.
    """

    function: Callable[[FloatArray], ArrayLike]
    jacobian: Callable[[FloatArray], ArrayLike]
    codim: int
    tolerance: float = 1e-4
    delta: float | None = None

    def residual(self, q: ArrayLike) -> float:
        """Norm of the residual at ``q``."""
        value = np.asarray(self.function(np.asarray(q, dtype=float)), dtype=float)
        return float(np.linalg.norm(value))


def make_ompl_constraint(constraint: PathConstraint, dof: int) -> Any:
    """An ``ompl.base.Constraint`` calling ``constraint``'s Python callables.

    Returns:
        The OMPL constraint; it counts its calls in ``function_calls`` and
        ``jacobian_calls``.
    """
    return _OmplConstraint(constraint, dof)


class _OmplConstraint(ob.Constraint):
    """Adapter: OMPL writes into ``out``; the user's callables return arrays."""

    def __init__(self, constraint: PathConstraint, dof: int) -> None:
        super().__init__(dof, constraint.codim, constraint.tolerance)
        self._function = constraint.function
        self._jacobian = constraint.jacobian
        self.function_calls = 0
        self.jacobian_calls = 0

    def function(self, x: FloatArray, out: FloatArray) -> None:
        self.function_calls += 1
        out[:] = np.asarray(self._function(np.asarray(x, dtype=float)), dtype=float).reshape(-1)

    def jacobian(self, x: FloatArray, out: FloatArray) -> None:
        self.jacobian_calls += 1
        out[:, :] = np.asarray(self._jacobian(np.asarray(x, dtype=float)), dtype=float)
