"""Path constraints between the solvers' values and the solution file's records, both ways.

The planner's constraints (:mod:`taskc.solvers.constraints`), once bound, are
written as :class:`~taskc.record.solution_model.PathConstraintRecords`; the check
reads them back into the same solver values and evaluates them with the same
code the planner's dense re-check uses, so the metric exists once.
Rotations are written as quaternions ``[x, y, z, w]`` with ``w >= 0``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from taskc.record.solution_model import (
    AxisRecord,
    JointRecord,
    OrientationRecord,
    PathConstraintRecords,
    PositionRecord,
)
from taskc.solvers.constraints import (
    JointRange,
    OrientationConstraint,
    OrientationTolerances,
    PathConstraintSpec,
    PositionRegion,
)

__all__ = ["constraint_records", "constraint_specs"]

Matrix = tuple[tuple[float, ...], ...]


def _quat(rotation: Matrix) -> list[float]:
    q = pin.Quaternion(np.asarray(rotation, dtype=float)).normalized()
    values = [float(q.x), float(q.y), float(q.z), float(q.w)]
    return [-v for v in values] if values[3] < 0 else values


def _matrix(quat: Sequence[float]) -> Matrix:
    x, y, z, w = (float(v) for v in quat)
    rotation = pin.Quaternion(w, x, y, z).normalized().toRotationMatrix()
    return tuple(tuple(float(v) for v in row) for row in rotation)


def _vector(values: Sequence[float]) -> tuple[float, float, float]:
    x, y, z = (float(v) for v in values)
    return (x, y, z)


def constraint_records(specs: Sequence[PathConstraintSpec]) -> PathConstraintRecords | None:
    """The file's records of resolved constraints (None for none).

    Raises:
        ValueError: An orientation constraint whose target is still "as at the
            start of the motion" (bind it first), or an unknown kind.
    """
    orientation: list[OrientationRecord] = []
    axis: list[AxisRecord] = []
    position: list[PositionRecord] = []
    joint: list[JointRecord] = []
    for spec in specs:
        if isinstance(spec, OrientationTolerances):
            if spec.rotation is None:
                raise ValueError(f"orientation constraint on '{spec.frame}' is not bound")
            orientation.append(
                OrientationRecord(
                    link=spec.frame,
                    quat=_quat(spec.rotation),
                    tolerance=list(spec.tolerances),
                    parameterization=spec.parameterization,
                    weight=spec.weight,
                )
            )
        elif isinstance(spec, OrientationConstraint):
            if spec.direction is None:
                raise ValueError(f"axis constraint on '{spec.frame}' is not bound")
            axis.append(
                AxisRecord(
                    link=spec.frame,
                    axis=list(spec.axis),
                    direction=list(spec.direction),
                    tolerance=spec.tolerance,
                )
            )
        elif isinstance(spec, PositionRegion):
            position.append(
                PositionRecord(
                    link=spec.frame,
                    target_point_offset=list(spec.offset),
                    box=None if spec.box is None else list(spec.box),
                    sphere=spec.radius,
                    xyz=list(spec.center),
                    quat=_quat(spec.rotation),
                    weight=spec.weight,
                )
            )
        elif isinstance(spec, JointRange):
            joint.append(
                JointRecord(
                    joint=spec.joint,
                    position=spec.position,
                    tolerance_above=spec.above,
                    tolerance_below=spec.below,
                    weight=spec.weight,
                )
            )
        else:
            raise ValueError(f"unsupported path constraint: {spec!r}")
    if not (orientation or axis or position or joint):
        return None
    return PathConstraintRecords(
        orientation=orientation or None,
        axis=axis or None,
        position=position or None,
        joint=joint or None,
    )


def constraint_specs(records: PathConstraintRecords | None) -> tuple[PathConstraintSpec, ...]:
    """The solver values of a segment's records, in the file's order by kind."""
    if records is None:
        return ()
    out: list[PathConstraintSpec] = []
    for o in records.orientation or ():
        x, y, z = (float(v) for v in o.tolerance)
        out.append(
            OrientationTolerances(o.link, _matrix(o.quat), (x, y, z), o.parameterization, o.weight)
        )
    for a in records.axis or ():
        out.append(
            OrientationConstraint(a.link, _vector(a.axis), _vector(a.direction), a.tolerance)
        )
    for p in records.position or ():
        out.append(
            PositionRegion(
                p.link,
                _vector(p.xyz),
                _vector(p.target_point_offset),
                _matrix(p.quat),
                None if p.box is None else _vector(p.box),
                p.sphere,
                p.weight,
            )
        )
    for j in records.joint or ():
        out.append(JointRange(j.joint, j.position, j.tolerance_above, j.tolerance_below, j.weight))
    return tuple(out)
