"""Path constraints on a frame's orientation, e.g. "keep the bottle upright".

Two kinds, for a frame that is a robot link, a tool frame, or an attached object
(which moves with its link):

* :class:`OrientationTolerances` is MoveIt's ``OrientationConstraint`` exactly:
  the rotation from the desired to the current orientation, as XYZ Euler angles
  or as a rotation vector (:mod:`taskc.solvers.orientation_error`), each
  component within its own tolerance. Task files' ``path_constraints`` become these.
* :class:`OrientationConstraint` keeps one axis of the frame within a cone about
  a world direction (the bottle's z axis within 0.1 rad of world z), for Python
  users who mean exactly that.

:func:`bind_constraints` resolves the frame in a scene once, so that the check
in the planner's inner loop is one forward-kinematics call. Bound constraints
share one interface: ``satisfied`` (the planner's test; for orientation tolerances
it keeps :data:`PLANNING_MARGIN` inside them), ``problem`` (the exact test of the dense
re-check and ``taskc check``), ``tightest`` and, for OMPL's
projection (:mod:`taskc.solvers.cone_residual`), a dead-zone residual that is
zero wherever the constraint holds (``codim``, ``dead_zone``, ``dead_zone_jacobian``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from taskc.robot.model import RobotModel
from taskc.scene import PlanningScene
from taskc.solvers.frames import resolve_frame
from taskc.solvers.orientation_error import (
    EPSILON,
    Parameterization,
    absolute_error,
    orientation_error,
    signed_components,
    signed_error,
    within,
)

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

#: The dead zone used for projection is this fraction of the tolerance (or of its
#: sine, for a cone), so that projected states satisfy the constraint strictly.
SHRINK = 0.98

#: The planner's test of MoveIt's orientation tolerances (``BoundTolerances.satisfied``)
#: keeps this fraction of each tolerance; ``problem`` (the dense re-check, ``taskc
#: check``) tests the tolerance itself. Like the padding of world objects while
#: planning: the straight lines the dense re-check interpolates between planned states
#: then rarely poke out of the tolerance, each of which cost a re-plan. MTC's
#: constrained.py demo, seeds 0-29 (load 5): 2 re-plans instead of 4, slowest plan
#: 2.6 s instead of 4.3 s, median 0.54 s against 0.42 s.
PLANNING_MARGIN = 0.99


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

    @property
    def resolved(self) -> OrientationConstraint:
        """The constraint with its direction fixed (as bound), for the solution file."""
        x, y, z = (float(v) for v in self.direction)
        return replace(self.spec, direction=(x, y, z))

    @property
    def tightest(self) -> float:
        """The smallest tolerance (rad)."""
        return self.spec.tolerance

    @property
    def codim(self) -> int:
        """Rows of the dead-zone residual."""
        return 2

    def problem(self, q_group: FloatArray) -> str:
        """Why ``q_group`` violates the cone, or ""."""
        if self.satisfied(q_group):
            return ""
        return (
            f"violates the path constraint on '{self.spec.frame}': its axis is "
            f"{self.angle(q_group):.3g} rad from the direction (tolerance {self.spec.tolerance:g})"
        )

    def dead_zone(self, q_group: FloatArray) -> FloatArray:
        """``v (1 - s/|v|)`` outside the (shrunk) cone, 0 inside; ``v`` = :meth:`residual`."""
        s = SHRINK * float(np.sin(self.spec.tolerance))
        v = self.residual(q_group)
        norm = float(np.linalg.norm(v))
        return np.asarray(v * (1.0 - s / norm)) if norm > s else np.zeros(2)

    def dead_zone_jacobian(self, q_group: FloatArray) -> FloatArray:
        """Jacobian of :meth:`dead_zone`, ``(2, dof)``."""
        s = SHRINK * float(np.sin(self.spec.tolerance))
        v = self.residual(q_group)
        norm = float(np.linalg.norm(v))
        if norm <= s:
            return np.zeros((2, len(q_group)))
        dr_dv = (1.0 - s / norm) * np.eye(2) + s * np.outer(v, v) / norm**3
        return np.asarray(dr_dv @ self.jacobian(q_group))


@dataclass(frozen=True)
class OrientationTolerances:
    """MoveIt's ``OrientationConstraint``: per-axis tolerances on the orientation error.

    Attributes:
        frame: A robot link or tool frame, or an attached object or its subframe.
        rotation: The desired orientation of ``frame`` as a 3×3 rotation matrix
            (row-major nested tuples) in the world frame, or None: the frame's
            orientation at the state the constraint is bound at (the start of
            the motion).
        tolerances: ``absolute_x/y/z_axis_tolerance`` (rad, >= 0); a value of
            π or more leaves that component free.
        parameterization: ``"xyz_euler_angles"`` (MoveIt's default) or
            ``"rotation_vector"`` (:mod:`taskc.solvers.orientation_error`).
        weight: MoveIt's relative importance of the constraint; MoveIt's
            ``decide`` (and so taskc's check) does not use it, it is recorded.
    """

    frame: str
    rotation: tuple[tuple[float, ...], ...] | None = None
    tolerances: tuple[float, float, float] = (0.1, 0.1, 0.1)
    parameterization: Parameterization = "xyz_euler_angles"
    weight: float = 1.0

    def __post_init__(self) -> None:
        tol = np.asarray(self.tolerances, dtype=float)
        if tol.shape != (3,) or not np.all(np.isfinite(tol)) or np.any(tol < 0):
            raise ValueError("orientation tolerances must be three non-negative angles (rad)")
        object.__setattr__(self, "tolerances", tuple(float(v) for v in tol))
        if self.parameterization not in ("xyz_euler_angles", "rotation_vector"):
            raise ValueError(
                "parameterization must be 'xyz_euler_angles' or 'rotation_vector', got "
                f"{self.parameterization!r}"
            )
        if self.rotation is not None:
            matrix = np.asarray(self.rotation, dtype=float)
            if matrix.shape != (3, 3) or not np.allclose(matrix @ matrix.T, np.eye(3), atol=1e-6):
                raise ValueError("the desired orientation must be a 3x3 rotation matrix")
            object.__setattr__(self, "rotation", tuple(tuple(float(v) for v in r) for r in matrix))
        if not self.weight >= 0:
            raise ValueError(f"constraint weight must be >= 0, got {self.weight}")


class BoundTolerances:
    """An :class:`OrientationTolerances` resolved in a scene, evaluated on group states."""

    def __init__(
        self, spec: OrientationTolerances, scene: PlanningScene, joint_indices: IntArray
    ) -> None:
        robot = scene.robot
        assert isinstance(robot, RobotModel)
        self.spec = spec
        self.link, offset = resolve_frame(scene, spec.frame)
        self._offset_rotation = np.array(offset.rotation)
        self._model = robot.model
        self._data = robot.model.createData()
        self._fid = robot.frame_id(self.link)
        self._q = np.array(scene.q, dtype=float)
        self._cols = np.asarray(joint_indices)
        self.tolerances = np.asarray(spec.tolerances)
        if spec.rotation is None:
            desired = self.rotation(self._q[self._cols])
        else:
            desired = np.asarray(spec.rotation, dtype=float)
        self._desired_inverse = np.ascontiguousarray(desired.T)
        # The error rotation D⁻¹ · R_link · R_offset as one pinocchio product (C++), and
        # the link's angular velocity turned into the frame's, for the Jacobian.
        self._desired_inverse_se3 = pin.SE3(self._desired_inverse, np.zeros(3))
        self._offset_se3 = pin.SE3(self._offset_rotation, np.zeros(3))
        self._link_to_frame = np.ascontiguousarray(self._offset_rotation.T)
        self._bounded = np.flatnonzero(self.tolerances < np.pi)
        self._zone = SHRINK * self.tolerances[self._bounded]
        self._zones = tuple(zip(self._bounded.tolist(), self._zone.tolist(), strict=True))
        self._inside = np.zeros(len(self._bounded))
        self._inside.setflags(write=False)
        self._rows = _as_slice(self._bounded)
        self._jacobian_cols = _as_slice(self._cols)
        self._z_tolerance = spec.tolerances[2]
        self._limits = tuple(PLANNING_MARGIN * t + EPSILON for t in spec.tolerances)
        self._desired = tuple(tuple(float(v) for v in row) for row in desired)

    @property
    def resolved(self) -> OrientationTolerances:
        """The constraint with its desired orientation fixed (as bound), for the solution file."""
        return replace(self.spec, rotation=self._desired)

    def rotation(self, q_group: FloatArray) -> FloatArray:
        """The frame's world orientation at ``q_group``."""
        q = self._q
        q[self._cols] = q_group
        pin.forwardKinematics(self._model, self._data, q)
        pose = pin.updateFramePlacement(self._model, self._data, self._fid)
        return np.asarray(pose.rotation @ self._offset_rotation)

    def _rotation_error(self, q_group: FloatArray) -> FloatArray:
        q = self._q
        q[self._cols] = q_group
        pin.forwardKinematics(self._model, self._data, q)
        pose = pin.updateFramePlacement(self._model, self._data, self._fid)
        return np.asarray((self._desired_inverse_se3 * pose * self._offset_se3).rotation)

    def error(self, q_group: FloatArray) -> FloatArray:
        """MoveIt's absolute per-axis error (rad) at ``q_group``."""
        return orientation_error(
            self._rotation_error(q_group), self.spec.parameterization, self.spec.tolerances[2]
        )

    def satisfied(self, q_group: FloatArray) -> bool:
        """The planner's test: MoveIt's ``decide`` on :data:`PLANNING_MARGIN` of each tolerance.

        :meth:`problem` tests the tolerances themselves.
        """
        error = absolute_error(
            self._rotation_error(q_group), self.spec.parameterization, self._z_tolerance
        )
        x, y, z = self._limits
        return error[0] < x and error[1] < y and error[2] < z

    @property
    def tightest(self) -> float:
        """The smallest tolerance (rad)."""
        return float(self.tolerances.min())

    @property
    def codim(self) -> int:
        """Rows of the dead-zone residual: one per bounded axis (tolerance below π)."""
        return len(self._bounded)

    def problem(self, q_group: FloatArray) -> str:
        """Why ``q_group`` violates the constraint (axis, error, tolerance), or ""."""
        error = self.error(q_group)
        if within(error, self.tolerances):
            return ""
        axis = int(np.argmax(error - self.tolerances))
        name = "xyz"[axis]
        return (
            f"violates the path constraint on '{self.spec.frame}': its orientation error about "
            f"{name} is {error[axis]:.3g} rad ({self.spec.parameterization}, tolerance "
            f"{self.tolerances[axis]:g})"
        )

    def dead_zone(self, q_group: FloatArray) -> FloatArray:
        """Per bounded axis, how far the signed error is beyond the (shrunk) tolerance.

        In plain floats (OMPL calls this for every projected state): the result is a
        shared read-only array of zeros inside the zone.
        """
        e = signed_components(self._rotation_error(q_group), self.spec.parameterization)
        excess = [
            v - zone if v > zone else v + zone if v < -zone else 0.0
            for v, zone in ((e[axis], zone) for axis, zone in self._zones)
        ]
        return np.array(excess) if any(excess) else self._inside

    def dead_zone_jacobian(self, q_group: FloatArray) -> FloatArray:
        """Jacobian of :meth:`dead_zone` with respect to the group's joints."""
        q = self._q
        q[self._cols] = q_group
        J = pin.computeFrameJacobian(
            self._model, self._data, q, self._fid, pin.ReferenceFrame.LOCAL
        )
        pose = pin.updateFramePlacement(self._model, self._data, self._fid)
        error = (self._desired_inverse_se3 * pose * self._offset_se3).rotation
        e, de_dw = signed_error(error, self.spec.parameterization)
        jac = (de_dw[self._rows] @ self._link_to_frame) @ J[3:, self._jacobian_cols]
        values = e.tolist()
        outside = [abs(values[axis]) > zone for axis, zone in self._zones]
        if not all(outside):
            jac *= np.array(outside, dtype=float)[:, np.newaxis]
        return np.asarray(jac)


def _as_slice(indices: IntArray) -> slice | IntArray:
    """``indices`` as a slice when they are consecutive (a view instead of a copy)."""
    if len(indices) and np.all(np.diff(indices) == 1):
        return slice(int(indices[0]), int(indices[-1]) + 1)
    return indices


@dataclass(frozen=True)
class PositionRegion:
    """MoveIt's ``PositionConstraint``: a point on a frame stays inside a box or a sphere.

    Attributes:
        frame: A robot link or tool frame, or an attached object or its subframe.
        offset: The point in ``frame`` (MoveIt's ``target_point_offset``), m.
        center: Centre of the region in the world frame, m.
        rotation: Orientation of the region (a 3×3 rotation matrix, row-major
            nested tuples) in the world frame.
        box: Full sizes ``(x, y, z)`` of a box region, or None.
        radius: Radius of a sphere region, or None.
        weight: MoveIt's relative importance; recorded, not used by the check.
    """

    frame: str
    center: tuple[float, float, float]
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rotation: tuple[tuple[float, ...], ...] = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    box: tuple[float, float, float] | None = None
    radius: float | None = None
    weight: float = 1.0

    def __post_init__(self) -> None:
        if (self.box is None) == (self.radius is None):
            raise ValueError("a position region is a box or a sphere, exactly one of them")
        if self.box is not None and not all(v > 0 for v in self.box):
            raise ValueError("box sizes of a position region must be positive")
        if self.radius is not None and not self.radius > 0:
            raise ValueError("the radius of a position region must be positive")


class BoundPosition:
    """A :class:`PositionRegion` resolved in a scene, evaluated on group states."""

    def __init__(self, spec: PositionRegion, scene: PlanningScene, joint_indices: IntArray) -> None:
        robot = scene.robot
        assert isinstance(robot, RobotModel)
        self.spec = spec
        self.link, offset = resolve_frame(scene, spec.frame)
        self._point_in_link = np.asarray(offset.act(np.asarray(spec.offset, dtype=float)))
        self._model = robot.model
        self._data = robot.model.createData()
        self._fid = robot.frame_id(self.link)
        self._q = np.array(scene.q, dtype=float)
        self._cols = np.asarray(joint_indices)
        self._center = np.asarray(spec.center, dtype=float)
        self._rotation_t = np.ascontiguousarray(np.asarray(spec.rotation, dtype=float).T)
        self._half = None if spec.box is None else 0.5 * np.asarray(spec.box, dtype=float)

    def local(self, q_group: FloatArray) -> FloatArray:
        """The point in the region's frame (relative to its centre) at ``q_group``."""
        q = self._q
        q[self._cols] = q_group
        pin.forwardKinematics(self._model, self._data, q)
        pose = pin.updateFramePlacement(self._model, self._data, self._fid)
        return np.asarray(self._rotation_t @ (pose.act(self._point_in_link) - self._center))

    def _excess(self, local: FloatArray, shrink: float) -> FloatArray:
        if self._half is not None:
            return np.asarray(np.maximum(np.abs(local) - shrink * self._half, 0.0))
        assert self.spec.radius is not None
        return np.array([max(float(np.linalg.norm(local)) - shrink * self.spec.radius, 0.0)])

    def satisfied(self, q_group: FloatArray) -> bool:
        """Whether the point is inside the region (MoveIt's ``decide``, up to 1e-9 m)."""
        return bool(np.all(self._excess(self.local(q_group), 1.0) <= 1e-9))

    @property
    def resolved(self) -> PositionRegion:
        """The constraint as given (nothing depends on the bound state)."""
        return self.spec

    @property
    def tightest(self) -> float:
        """Position regions do not ask for projection by themselves (rad scale: none)."""
        return math.inf

    @property
    def codim(self) -> int:
        """Rows of the dead-zone residual: 3 for a box, 1 for a sphere."""
        return 3 if self._half is not None else 1

    def problem(self, q_group: FloatArray) -> str:
        """Why ``q_group`` violates the region, or ""."""
        excess = float(self._excess(self.local(q_group), 1.0).max())
        if excess <= 1e-9:
            return ""
        region = "box" if self._half is not None else "sphere"
        return (
            f"violates the position constraint on '{self.spec.frame}': its point is "
            f"{excess:.3g} m outside the {region}"
        )

    def dead_zone(self, q_group: FloatArray) -> FloatArray:
        """Signed excess beyond the (shrunk) region: per axis (box) or radial (sphere)."""
        local = self.local(q_group)
        excess = self._excess(local, SHRINK)
        return np.asarray(np.sign(local) * excess) if self._half is not None else excess

    def dead_zone_jacobian(self, q_group: FloatArray) -> FloatArray:
        """Jacobian of :meth:`dead_zone` with respect to the group's joints."""
        q = self._q
        q[self._cols] = q_group
        J = pin.computeFrameJacobian(
            self._model, self._data, q, self._fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
        )[:, self._cols]
        pose = pin.updateFramePlacement(self._model, self._data, self._fid)
        point = np.asarray(pose.act(self._point_in_link))
        r = point - np.asarray(pose.translation)
        skew = np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])
        local_jacobian = self._rotation_t @ (J[:3] - skew @ J[3:])
        local = self._rotation_t @ (point - self._center)
        if self._half is not None:
            outside = np.abs(local) > SHRINK * self._half
            return np.asarray(local_jacobian * outside[:, np.newaxis])
        norm = float(np.linalg.norm(local))
        assert self.spec.radius is not None
        if norm <= SHRINK * self.spec.radius:
            return np.zeros((1, len(q_group)))
        return np.asarray((local / norm) @ local_jacobian).reshape(1, -1)


@dataclass(frozen=True)
class JointRange:
    """MoveIt's ``JointConstraint``: ``position - below <= q[joint] <= position + above``.

    Attributes:
        joint: The joint (a one-variable joint).
        position: The wanted position (rad or m).
        above: ``tolerance_above``.
        below: ``tolerance_below``.
        weight: MoveIt's relative importance; recorded, not used by the check.
    """

    joint: str
    position: float
    above: float
    below: float
    weight: float = 1.0

    def __post_init__(self) -> None:
        if not (self.above >= 0 and self.below >= 0):
            raise ValueError("joint constraint tolerances must be >= 0")


class BoundJoint:
    """A :class:`JointRange` resolved for a group (a joint outside it keeps its value)."""

    def __init__(self, spec: JointRange, scene: PlanningScene, joint_indices: IntArray) -> None:
        robot = scene.robot
        assert isinstance(robot, RobotModel)
        self.spec = spec
        index = robot.joint_index(spec.joint)
        columns = [int(i) for i in np.asarray(joint_indices)]
        self._column = columns.index(index) if index in columns else None
        self._fixed = float(scene.q[index])
        self._low = spec.position - spec.below - EPSILON
        self._high = spec.position + spec.above + EPSILON
        self._zone_low = spec.position - SHRINK * spec.below
        self._zone_high = spec.position + SHRINK * spec.above

    def value(self, q_group: FloatArray) -> float:
        """The joint's position at ``q_group``."""
        return self._fixed if self._column is None else float(q_group[self._column])

    def satisfied(self, q_group: FloatArray) -> bool:
        """Whether the joint is within its range (MoveIt's ``decide``)."""
        return self._low <= self.value(q_group) <= self._high

    @property
    def resolved(self) -> JointRange:
        """The constraint as given (nothing depends on the bound state)."""
        return self.spec

    @property
    def tightest(self) -> float:
        """Joint ranges do not ask for projection by themselves."""
        return math.inf

    @property
    def codim(self) -> int:
        """One residual row for a joint of the group, none for a joint outside it."""
        return 0 if self._column is None else 1

    def problem(self, q_group: FloatArray) -> str:
        """Why ``q_group`` violates the range, or ""."""
        if self.satisfied(q_group):
            return ""
        s = self.spec
        return (
            f"violates the joint constraint on '{s.joint}': {self.value(q_group):.4g} is outside "
            f"[{s.position - s.below:.4g}, {s.position + s.above:.4g}]"
        )

    def dead_zone(self, q_group: FloatArray) -> FloatArray:
        """How far the joint is beyond the (shrunk) range (signed); empty outside the group."""
        if self._column is None:
            return np.zeros(0)
        v = self.value(q_group)
        return np.array([max(v - self._zone_high, 0.0) + min(v - self._zone_low, 0.0)])

    def dead_zone_jacobian(self, q_group: FloatArray) -> FloatArray:
        """A unit row on the joint's column where the joint is beyond the range."""
        if self._column is None:
            return np.zeros((0, len(q_group)))
        row = np.zeros((1, len(q_group)))
        v = self.value(q_group)
        if v > self._zone_high or v < self._zone_low:
            row[0, self._column] = 1.0
        return row


BoundPathConstraint = BoundConstraint | BoundTolerances | BoundPosition | BoundJoint
"""A path constraint resolved in a scene."""

PathConstraintSpec = OrientationConstraint | OrientationTolerances | PositionRegion | JointRange
"""Any path constraint a solver takes."""


def bind_constraints(
    constraints: Sequence[PathConstraintSpec] | None,
    scene: PlanningScene,
    joint_indices: IntArray,
) -> list[BoundPathConstraint]:
    """Resolve ``constraints`` (None: none) in ``scene`` for states of the given group columns.

    Raises:
        TypeError: A constraint of an unsupported type.
        SceneError: An unknown frame, or a world object's frame.
    """
    out: list[BoundPathConstraint] = []
    for spec in constraints or ():
        if isinstance(spec, OrientationConstraint):
            out.append(BoundConstraint(spec, scene, joint_indices))
        elif isinstance(spec, OrientationTolerances):
            out.append(BoundTolerances(spec, scene, joint_indices))
        elif isinstance(spec, PositionRegion):
            out.append(BoundPosition(spec, scene, joint_indices))
        elif isinstance(spec, JointRange):
            out.append(BoundJoint(spec, scene, joint_indices))
        else:
            raise TypeError(f"unsupported path constraint: {spec!r}")
    return out


def resolved_constraints(
    constraints: Sequence[BoundPathConstraint],
) -> tuple[PathConstraintSpec, ...]:
    """The bound constraints as specs that no longer depend on a state, duplicates dropped.

    A desired orientation or direction left to "as at the start of the motion"
    is fixed to the bound one, so the result describes the motion by itself
    (what the solution file records and ``taskc check`` verifies).
    """
    out: list[PathConstraintSpec] = []
    for c in constraints:
        spec = c.resolved
        if spec not in out:
            out.append(spec)
    return tuple(out)


def constraint_problem(constraints: Sequence[BoundPathConstraint], q_group: FloatArray) -> str:
    """``"violates the path constraint on 'x': ..."`` for the first violated one, or ""."""
    for c in constraints:
        problem = c.problem(q_group)
        if problem:
            return problem
    return ""


def full_state_problem(
    constraints: Sequence[BoundPathConstraint], joint_indices: IntArray
) -> Callable[[FloatArray], str] | None:
    """:func:`constraint_problem` on full states, for the dense re-check (None if none)."""
    if not constraints:
        return None
    columns = np.asarray(joint_indices)

    def problem(q: FloatArray) -> str:
        return constraint_problem(constraints, q[columns])

    return problem
