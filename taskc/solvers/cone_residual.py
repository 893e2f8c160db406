"""A dead-zone residual that is zero wherever the path constraints hold, for OMPL's projection.

OMPL's ``ProjectedStateSpace`` plans on ``{q : F(q) = 0}`` by projecting every
sample and motion step with Newton's method. A tolerance is an inequality, so
each bound constraint (:mod:`taskc.solvers.constraints`) contributes a
*dead-zone* residual: zero inside its (slightly shrunk) tolerance, the excess
beyond it outside. For a cone about an axis that is ``v (1 - s / |v|)`` with
``v`` the axis's component orthogonal to the direction and ``s`` the
tolerance's sine; for MoveIt's per-axis orientation tolerances it is, per
bounded axis, the signed error beyond the tolerance. States that satisfy every
constraint are on the "manifold" unchanged; others are pulled onto its
boundary. The validity checker still tests the constraints themselves (a cone
state on the wrong hemisphere also has a small residual).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from taskc.solvers.base import FloatArray
from taskc.solvers.constraints import BoundPathConstraint
from taskc.solvers.path_constraint import PathConstraint

#: Residual norm accepted as "on the manifold" (OMPL's constraint tolerance).
TOLERANCE = 1e-6

#: Joint-space step (rad) of OMPL's walks on the manifold: between the states its
#: motion check projects and validates, and of the path it returns. About the
#: unconstrained planner's motion-check step on the Panda arm (``resolution`` 0.008 ×
#: its 13 rad joint-box diagonal); OMPL's default 0.05 made every walk twice as many
#: projections. MTC's constrained.py demo (``tasks/constrained.yaml``), seeds 0-29:
#: planning median 0.26 s, slowest 3.7 s at 0.1; at 0.05, seeds 0-9, median 1.1 s and
#: up to 11 s; at 0.15 and 0.2 the medians were about the same (0.22, 0.23 s) but the
#: straight lines between the path's states failed the dense re-check 10 and 37
#: times instead of 4 (each a re-plan, which keeps this step).
DELTA = 0.1


def cone_constraint(constraints: Sequence[BoundPathConstraint]) -> PathConstraint:
    """The stacked dead-zone residual of ``constraints``."""
    if len(constraints) == 1:
        (only,) = constraints
        return PathConstraint(
            only.dead_zone,
            only.dead_zone_jacobian,
            codim=only.codim,
            tolerance=TOLERANCE,
            delta=DELTA,
        )

    def function(q: FloatArray) -> FloatArray:
        return np.concatenate([c.dead_zone(q) for c in constraints])

    def jacobian(q: FloatArray) -> FloatArray:
        return np.vstack([c.dead_zone_jacobian(q) for c in constraints])

    codim = sum(c.codim for c in constraints)
    return PathConstraint(function, jacobian, codim=codim, tolerance=TOLERANCE, delta=DELTA)
