"""Path constraints on a frame's orientation, e.g. "keep the bottle upright".

An :class:`OrientationConstraint` keeps an axis of a frame (a robot link, a tool
frame, or an attached object, which moves with its link) within ``tolerance``
radians of a world direction: the bottle's z axis within 0.1 rad of world z.
MoveIt expresses the same with an ``OrientationConstraint`` and its axis
tolerances; a cone about one axis is what "upright" means and what sampling
planners can keep.

:func:`bind_constraints` resolves the frame in a scene once, so that the check
in the planner's inner loop is one forward-kinematics call.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from taskc.robot.model import RobotModel
from taskc.scene import PlanningScene
from taskc.solvers.frames import resolve_frame

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


@dataclass(frozen=True)
class OrientationConstraint:
    """Keep ``axis`` (in ``frame``) within ``tolerance`` rad of ``direction`` (world).

    Attributes:
        frame: A robot link or tool frame, or an attached object or its
            subframe (``"bottle"``, ``"bottle/tip"``).
        axis: The constrained axis, in ``frame`` (normalized on use).
        direction: The world direction it must stay close to (normalized), or
            None: the axis's world direction at the state the constraint is
            bound at (the start of the motion), i.e. "keep it as it is".
        tolerance: Largest angle (rad) between them, in (0, π).
    """

    frame: str
    axis: tuple[float, float, float] = (0.0, 0.0, 1.0)
    direction: tuple[float, float, float] | None = (0.0, 0.0, 1.0)
    tolerance: float = 0.1

    def __post_init__(self) -> None:
        for name in ("axis", "direction"):
            if getattr(self, name) is None and name == "direction":
                continue
            value = np.asarray(getattr(self, name), dtype=float)
            if (
                value.shape != (3,)
                or not np.all(np.isfinite(value))
                or np.linalg.norm(value) < 1e-9
            ):
                raise ValueError(f"{name} of an orientation constraint must be a non-zero 3-vector")
            object.__setattr__(self, name, tuple(float(v) for v in value / np.linalg.norm(value)))
        if not 0.0 < self.tolerance < np.pi:
            raise ValueError(f"orientation tolerance must be in (0, pi) rad, got {self.tolerance}")


class BoundConstraint:
    """An :class:`OrientationConstraint` resolved in a scene, evaluated on group states.

    ``angle(q_group)`` is the angle between the frame's axis and the direction;
    ``residual``/``jacobian`` give the component of the world axis orthogonal to
    the direction (co-dimension 2, zero when aligned), for projection.
    """

    def __init__(
        self, spec: OrientationConstraint, scene: PlanningScene, joint_indices: IntArray
    ) -> None:
        robot = scene.robot
        assert isinstance(robot, RobotModel)
        base = scene.q
        self.spec = spec
        self.robot = robot
        self.link, self.offset = resolve_frame(scene, spec.frame)
        self.axis_local = self.offset.rotation @ np.asarray(spec.axis)
        self._model = robot.model
        self._data = robot.model.createData()
        self._fid = robot.frame_id(self.link)
        self._q = np.array(base, dtype=float)
        self._cols = np.asarray(joint_indices)
        if spec.direction is None:  # keep the axis where it is at the bound state
            axis = self.world_axis(self._q[self._cols])
            self.direction = axis / np.linalg.norm(axis)
        else:
            self.direction = np.asarray(spec.direction)
        # An orthonormal basis of the plane orthogonal to the direction.
        helper = np.eye(3)[int(np.argmin(np.abs(self.direction)))]
        e1 = np.cross(self.direction, helper)
        e1 /= np.linalg.norm(e1)
        self.basis = np.vstack([e1, np.cross(self.direction, e1)])
        self.cos_tolerance = float(np.cos(spec.tolerance))

    def world_axis(self, q_group: FloatArray) -> FloatArray:
        """The constrained axis in the world frame at the group state ``q_group``."""
        q = self._q
        q[self._cols] = q_group
        pin.forwardKinematics(self._model, self._data, q)
        pose = pin.updateFramePlacement(self._model, self._data, self._fid)
        return np.asarray(pose.rotation @ self.axis_local)

    def angle(self, q_group: FloatArray) -> float:
        """Angle (rad) between the axis and the direction."""
        c = float(self.world_axis(q_group) @ self.direction)
        return float(np.arccos(np.clip(c, -1.0, 1.0)))

    def satisfied(self, q_group: FloatArray) -> bool:
        """Whether the axis is within the tolerance of the direction."""
        return float(self.world_axis(q_group) @ self.direction) >= self.cos_tolerance

    def residual(self, q_group: FloatArray) -> FloatArray:
        """Components of the world axis orthogonal to the direction, shape ``(2,)``."""
        return np.asarray(self.basis @ self.world_axis(q_group))

    def jacobian(self, q_group: FloatArray) -> FloatArray:
        """Jacobian of :meth:`residual` with respect to the group's joints, ``(2, dof)``."""
        q = self._q
        q[self._cols] = q_group
        J = pin.computeFrameJacobian(
            self._model, self._data, q, self._fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        )[3:, self._cols]
        pose = self._data.oMf[self._fid]
        axis = pose.rotation @ self.axis_local
        # d(axis)/dt = ω × axis = -[axis]× ω
        skew = np.array(
            [[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]]
        )
        return np.asarray(self.basis @ (-skew @ J))


def bind_constraints(
    constraints: Sequence[OrientationConstraint] | None,
    scene: PlanningScene,
    joint_indices: IntArray,
) -> list[BoundConstraint]:
    """Resolve ``constraints`` (None: none) in ``scene`` for states of the given group columns.

    Raises:
        TypeError: A constraint of an unsupported type.
        SceneError: An unknown frame, or a world object's frame.
    """
    out = []
    for spec in constraints or ():
        if not isinstance(spec, OrientationConstraint):
            raise TypeError(f"unsupported path constraint: {spec!r}")
        out.append(BoundConstraint(spec, scene, joint_indices))
    return out


def constraint_problem(constraints: Sequence[BoundConstraint], q_group: FloatArray) -> str:
    """``"violates the path constraint on 'x': ..."`` for the first violated one, or ""."""
    for c in constraints:
        if not c.satisfied(q_group):
            return (
                f"violates the path constraint on '{c.spec.frame}': its axis is "
                f"{c.angle(q_group):.3g} rad from the direction (tolerance {c.spec.tolerance:g})"
            )
    return ""


def full_state_problem(
    constraints: Sequence[BoundConstraint], joint_indices: IntArray
) -> Callable[[FloatArray], str] | None:
    """:func:`constraint_problem` on full states, for the dense re-check (None if none)."""
    if not constraints:
        return None
    columns = np.asarray(joint_indices)

    def problem(q: FloatArray) -> str:
        return constraint_problem(constraints, q[columns])

    return problem
