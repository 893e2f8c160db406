"""A replayed motion against the path constraints its segment records (MoveIt's metrics).

The records are read back into the planner's own constraint values and bound
in the replayed scene at the segment's start (so an attached object is where
the replay put it, not where the file says), then evaluated with the code of
the planner's dense re-check (:mod:`taskc.solvers.constraints`): one
implementation of MoveIt's orientation, position and joint metrics. Every
waypoint and every state the collision check interpolates between them is
tested; a violation is reported once per constraint and episode, where it starts.

Given the task's constraints of the segment's stage (``taskc check --task``),
:func:`constraint_mismatches` says where the file's records differ from them:
the file alone could drop a constraint and pass.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from taskc.check.motion import Issue
from taskc.errors import TaskcError
from taskc.record.solution_model import PathConstraintRecords
from taskc.scene import PlanningScene

if TYPE_CHECKING:
    from taskc.solvers.constraints import PathConstraintSpec

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def _where(s: float) -> str:
    """``"waypoint 14"`` at a waypoint, ``"between waypoints 14 and 15, the state"`` between."""
    k = int(np.floor(s + 1e-9))
    if abs(s - k) <= 1e-9:
        return f"waypoint {k}"
    return f"between waypoints {k} and {k + 1}, the state"


def constraint_issues(
    records: PathConstraintRecords,
    scene: PlanningScene,
    columns: IntArray,
    waypoint: FloatArray,
    times: FloatArray,
    states: FloatArray,
) -> list[Issue]:
    """Where the replayed states leave the recorded path constraints.

    Args:
        records: The segment's ``path_constraints``.
        scene: The replayed scene at the segment's start (state, attached objects).
        columns: State indices of the segment's joints.
        waypoint: For each state, its position along the waypoints (``k`` at
            waypoint ``k``, fractions in between), shape ``(M,)``.
        times: The time of each state, ``(M,)``.
        states: Full robot states, ``(M, nq)``.

    Returns:
        One ``(time, "path_constraint", message)`` per constraint and episode,
        e.g. ``waypoint 14 violates the path constraint on 'object': its
        orientation error about x is 0.132 rad (rotation_vector, tolerance 0.1)``.
    """
    from taskc.record.constraint_records import constraint_specs
    from taskc.solvers.constraints import bind_constraints

    try:
        bound = bind_constraints(constraint_specs(records), scene, columns)
    except (TaskcError, ValueError) as error:
        return [(0.0, "path_constraint", f"path_constraints: {error}")]
    issues: list[Issue] = []
    for constraint in bound:
        outside = False
        for s, t, q in zip(waypoint, times, states, strict=True):
            problem = constraint.problem(q[columns])
            if problem and not outside:
                issues.append((float(t), "path_constraint", f"{_where(float(s))} {problem}"))
            outside = bool(problem)
    return issues


# -- against the task ---------------------------------------------------------------------------


def _numbers(values: Sequence[float] | FloatArray) -> str:
    return "[" + ", ".join(f"{float(v):g}" for v in values) + "]"


def _quat(rotation: Sequence[Sequence[float]]) -> list[float]:
    import pinocchio as pin

    q = pin.Quaternion(np.asarray(rotation, dtype=float)).normalized()
    values = [float(q.x), float(q.y), float(q.z), float(q.w)]
    return [-v for v in values] if values[3] < 0 else values


def describe(spec: PathConstraintSpec) -> str:
    """``the orientation of 'object' within [0.1, 0.1, 3.14] rad (rotation_vector)``, etc."""
    from taskc.solvers.constraints import (
        JointRange,
        OrientationConstraint,
        OrientationTolerances,
        PositionRegion,
    )

    if isinstance(spec, OrientationTolerances):
        text = (
            f"the orientation of '{spec.frame}' within {_numbers(spec.tolerances)} rad "
            f"({spec.parameterization})"
        )
        return text if spec.rotation is None else f"{text} of {_numbers(_quat(spec.rotation))}"
    if isinstance(spec, OrientationConstraint):
        text = f"the axis {_numbers(spec.axis)} of '{spec.frame}' within {spec.tolerance:g} rad"
        return text if spec.direction is None else f"{text} of {_numbers(spec.direction)}"
    if isinstance(spec, PositionRegion):
        region = (
            f"a box {_numbers(spec.box)}"
            if spec.box is not None
            else f"a sphere of {spec.radius:g}"
        )
        text = f"the point {_numbers(spec.offset)} of '{spec.frame}' in {region} at "
        text += _numbers(spec.center)
        if not np.allclose(np.asarray(spec.rotation), np.eye(3), atol=1e-12):
            text += f" turned {_numbers(_quat(spec.rotation))}"
        return text
    assert isinstance(spec, JointRange)
    return (
        f"{spec.joint} within {_numbers([spec.position - spec.below, spec.position + spec.above])}"
    )


def _close(a: Sequence[float] | None, b: Sequence[float] | None) -> bool:
    if a is None or b is None:
        return a is None and b is None
    return bool(np.allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), atol=1e-9))


def _same_rotation(a: object, b: object) -> bool:
    ra, rb = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    cos = (float(np.trace(ra.T @ rb)) - 1.0) / 2.0
    return float(np.arccos(np.clip(cos, -1.0, 1.0))) <= ROTATION_TOLERANCE


#: Largest angle (rad) between a recorded and an expected target orientation.
ROTATION_TOLERANCE = 1e-6


def _matches(task: PathConstraintSpec, recorded: PathConstraintSpec, targets: list[object]) -> bool:
    """Whether ``recorded`` is ``task``'s constraint; ``targets``: its possible bound values."""
    from taskc.solvers.constraints import (
        JointRange,
        OrientationConstraint,
        OrientationTolerances,
        PositionRegion,
    )

    if type(task) is not type(recorded):
        return False
    if isinstance(task, OrientationTolerances):
        assert isinstance(recorded, OrientationTolerances)
        if not (
            task.frame == recorded.frame
            and _close(task.tolerances, recorded.tolerances)
            and task.parameterization == recorded.parameterization
            and _close([task.weight], [recorded.weight])
        ):
            return False
        rotations: list[object] = [task.rotation] if task.rotation is not None else targets
        return any(_same_rotation(w, recorded.rotation) for w in rotations)
    if isinstance(task, OrientationConstraint):
        assert isinstance(recorded, OrientationConstraint)
        if not (
            task.frame == recorded.frame
            and _close(task.axis, recorded.axis)
            and _close([task.tolerance], [recorded.tolerance])
        ):
            return False
        directions: list[object] = [task.direction] if task.direction is not None else targets
        return any(_close(w, recorded.direction) for w in directions)  # type: ignore[arg-type]
    if isinstance(task, PositionRegion):
        assert isinstance(recorded, PositionRegion)
        return (
            task.frame == recorded.frame
            and _close(task.center, recorded.center)
            and _close(task.offset, recorded.offset)
            and _same_rotation(task.rotation, recorded.rotation)
            and _close(task.box, recorded.box)
            and _close(
                None if task.radius is None else [task.radius],
                None if recorded.radius is None else [recorded.radius],
            )
            and _close([task.weight], [recorded.weight])
        )
    assert isinstance(task, JointRange) and isinstance(recorded, JointRange)
    return task.joint == recorded.joint and _close(
        [task.position, task.above, task.below, task.weight],
        [recorded.position, recorded.above, recorded.below, recorded.weight],
    )


def constraint_mismatches(
    expected: Sequence[PathConstraintSpec],
    records: PathConstraintRecords | None,
    scene: PlanningScene,
    columns: IntArray,
    ends: tuple[FloatArray, FloatArray],
) -> list[Issue]:
    """How a segment's recorded constraints differ from those the task gives its stage.

    A task constraint whose target is "as at the start of the motion" matches a
    record whose target is the frame's orientation (or axis direction) at the
    segment's first or last waypoint: a motion planned backward starts from its end.

    Args:
        expected: The stage's constraints in the task.
        records: The segment's records.
        scene: The replayed scene at the segment's start.
        columns: State indices of the segment's joints.
        ends: The full states at the segment's first and last waypoints.
    """
    from taskc.record.constraint_records import constraint_specs
    from taskc.solvers.constraints import bind_constraints

    recorded = list(constraint_specs(records))
    issues: list[Issue] = []
    unmatched = list(recorded)
    for spec in expected:
        try:
            targets = [
                _target(bind_constraints([spec], scene.with_state(q), columns)[0].resolved)
                for q in ends
            ]
        except (TaskcError, ValueError) as error:
            message = f"the task keeps {describe(spec)} along this motion, which cannot be "
            issues.append((None, "path_constraint", message + f"evaluated here: {error}"))
            continue
        match = next((r for r in unmatched if _matches(spec, r, targets)), None)
        if match is None:
            message = (
                f"the task keeps {describe(spec)} along this motion, the file records no such "
                "constraint"
            )
            issues.append((None, "path_constraint", message))
        else:
            unmatched.remove(match)
    for spec in unmatched:
        message = "the file records a constraint the task does not give this stage: "
        issues.append((None, "path_constraint", message + describe(spec)))
    return issues


def _target(spec: PathConstraintSpec) -> object:
    """The bound target of an orientation constraint or axis cone (None for the others)."""
    from taskc.solvers.constraints import OrientationConstraint, OrientationTolerances

    if isinstance(spec, OrientationTolerances):
        return spec.rotation
    if isinstance(spec, OrientationConstraint):
        return spec.direction
    return None
