"""A dead-zone residual that is zero inside orientation cones, for OMPL's projection.

OMPL's ``ProjectedStateSpace`` plans on ``{q : F(q) = 0}`` by projecting every
sample and motion step with Newton's method. An orientation *tolerance* is an
inequality, so each :class:`~taskc.solvers.constraints.BoundConstraint`
contributes ``r = v (1 - s / |v|)`` when ``|v| > s`` and ``0`` otherwise, where
``v`` is the component of the frame's axis orthogonal to the wanted direction
(``|v| = sin θ``) and ``s`` the sine of the tolerance, slightly shrunk so that
projected states satisfy the cone strictly. States inside every cone are on
the "manifold" unchanged; others are pulled onto the cone's boundary. A state
on the wrong hemisphere (``θ > π/2``) also has a small ``|v|``; the validity
checker rejects it, since it tests the cone itself.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from taskc.solvers.base import FloatArray
from taskc.solvers.constraints import BoundConstraint
from taskc.solvers.path_constraint import PathConstraint

#: The cone used for projection is this fraction of the tolerance's sine.
SHRINK = 0.98

#: Residual norm accepted as "on the manifold" (OMPL's constraint tolerance).
TOLERANCE = 1e-6


def cone_constraint(constraints: Sequence[BoundConstraint]) -> PathConstraint:
    """The stacked dead-zone residual of ``constraints`` (co-dimension 2 each)."""
    sines = [SHRINK * float(np.sin(c.spec.tolerance)) for c in constraints]

    def function(q: FloatArray) -> FloatArray:
        out = []
        for c, s in zip(constraints, sines, strict=True):
            v = c.residual(q)
            norm = float(np.linalg.norm(v))
            out.append(v * (1.0 - s / norm) if norm > s else np.zeros(2))
        return np.concatenate(out)

    def jacobian(q: FloatArray) -> FloatArray:
        rows = []
        for c, s in zip(constraints, sines, strict=True):
            v = c.residual(q)
            norm = float(np.linalg.norm(v))
            if norm <= s:
                rows.append(np.zeros((2, len(q))))
                continue
            dr_dv = (1.0 - s / norm) * np.eye(2) + s * np.outer(v, v) / norm**3
            rows.append(dr_dv @ c.jacobian(q))
        return np.vstack(rows)

    return PathConstraint(function, jacobian, codim=2 * len(constraints), tolerance=TOLERANCE)
