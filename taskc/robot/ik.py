"""Inverse kinematics: damped least squares with joint limits and seeded random restarts.

Each attempt runs a Levenberg–Marquardt iteration on the 6-D pose error expressed in the
moving frame, ``e = log6(M(q)⁻¹ · T)``:

    dq = Jᵀ (J Jᵀ + λ I)⁻¹ e,    λ = λ₀ + w · eᵀe

(error-dependent damping after Sugihara, "Solvability-unconcerned inverse kinematics by
the Levenberg–Marquardt method", IEEE T-RO 2011), clipped into the joint limits after
every step. An attempt that stops improving for a few iterations is abandoned early and
restarted from a uniformly random configuration: from random seeds, restarts are cheaper
than trying to rescue a seed stuck at a joint limit. The 6×6 system is solved with
``eigenpy.LDLT``, several times cheaper than ``numpy.linalg.solve`` at this size.

A revolute joint whose limits span more than a full turn (the UR arms' ±2π) reaches the
same pose at angles 2π apart. Each solution's such joints are moved to the value nearest
the seed that is within the limits (``wrap_toward``), before the duplicate test: a random
restart that lands a turn away from the seed gives the seed's branch, not a second
solution a full turn away that a planner would then have to unwind (MoveIt's IK plugins
get the same effect by searching near the seed).
"""

from __future__ import annotations

import time
import weakref
from collections.abc import Callable

import eigenpy
import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from taskc.robot.model import RobotModel

FloatArray = NDArray[np.float64]
Validity = Callable[[FloatArray], bool]

_LOCAL = pin.ReferenceFrame.LOCAL
_DIAG6 = np.diag_indices(6)

#: Solver constants, tuned on random reachable Panda poses (bench/bench_kinematics.py).
_DAMPING = 1e-4  # λ₀
_ERROR_DAMPING = 0.1  # w
_STALL_ITERATIONS = 5  # abandon an attempt after this many steps without a 10 % drop in eᵀe
_MAX_ITERATIONS = 100  # per attempt
_TURN = 2.0 * np.pi
_ROUNDING = 1e-9  # limits written as ±3.14159265359 span a turn, not more
#: Pinocchio's single-axis revolute joint models (continuous joints, nq = 2, are refused
#: when the robot loads).
_REVOLUTE = frozenset(
    {"JointModelRX", "JointModelRY", "JointModelRZ", "JointModelRevoluteUnaligned"}
)
_WRAPPED: weakref.WeakKeyDictionary[RobotModel, NDArray[np.int64]] = weakref.WeakKeyDictionary()


def wrapping_joints(robot: RobotModel) -> NDArray[np.int64]:
    """State indices of the revolute joints whose limits span more than a full turn."""
    found = _WRAPPED.get(robot)
    if found is None:
        model = robot.model
        found = np.array(
            [
                joint.idx_q
                for joint in model.joints[1:]
                if joint.nq == 1
                and joint.shortname() in _REVOLUTE
                and robot.upper[joint.idx_q] - robot.lower[joint.idx_q] > _TURN + _ROUNDING
            ],
            dtype=np.int64,
        )
        _WRAPPED[robot] = found
    return found


def wrap_toward(
    q: FloatArray,
    reference: FloatArray,
    indices: NDArray[np.int64],
    lower: FloatArray,
    upper: FloatArray,
) -> None:
    """Move ``q[indices]`` by whole turns to the values nearest ``reference`` within limits.

    ``q`` is changed in place; ``lower`` and ``upper`` are the limits of the whole state.
    A value with no other in-limit turn keeps its own.
    """
    if not len(indices):
        return
    values = q[indices]
    turns = np.round((reference[indices] - values) / _TURN)
    best = values.copy()
    for shift in (-1.0, 0.0, 1.0):
        moved = values + (turns + shift) * _TURN
        inside = (moved >= lower[indices]) & (moved <= upper[indices])
        closer = np.abs(moved - reference[indices]) < np.abs(best - reference[indices])
        best = np.where(inside & closer, moved, best)
    q[indices] = best


def solution_distance(a: FloatArray, b: FloatArray) -> float:
    """Distance between two solutions: the sum of absolute joint differences (MoveIt's)."""
    return float(np.abs(a - b).sum())


def solve_ik(
    robot: RobotModel,
    group: str,
    frame: str,
    target: pin.SE3,
    *,
    offset: pin.SE3 | None = None,
    seed: FloatArray | None = None,
    rng: np.random.Generator | None = None,
    is_valid: Validity | None = None,
    max_solutions: int = 1,
    min_solution_distance: float = 0.1,
    timeout: float = 0.05,
    max_attempts: int | None = None,
    position_tolerance: float = 1e-4,
    rotation_tolerance: float = 1e-3,
) -> list[FloatArray]:
    """Joint states of ``group`` that put ``frame`` (times ``offset``) at ``target``.

    The seed is tried first, then random configurations of the group's joints drawn
    from ``rng``. Joints outside the group keep their values from ``seed``. Unreachable
    targets are not an error: the search ends at the timeout (or ``max_attempts``)
    and returns what it found, possibly nothing.

    Args:
        robot: The robot.
        group: The planning group whose joints move.
        frame: A link or tool frame of the robot.
        target: The wanted world pose of ``frame · offset``.
        offset: A pose in ``frame`` (e.g. a grasp frame); identity when None.
        seed: A full state vector tried first (default: the robot's neutral state).
        rng: Source of the random restarts; a fixed ``default_rng(0)`` when None, so
            the same inputs give the same solutions.
        is_valid: Extra acceptance test on a solution (e.g. collision-free).
        max_solutions: Stop after this many distinct solutions.
        min_solution_distance: A new solution closer than this (``solution_distance``,
            rad) to an earlier one is dropped as a duplicate.
        timeout: Wall-clock budget in seconds.
        max_attempts: Optional cap on the number of attempts (seed included).
        position_tolerance: Accepted position error, m.
        rotation_tolerance: Accepted rotation error, rad.

    Returns:
        Full state vectors, in the order found, each within the joint limits and the
        tolerances, joints with more than a full turn of range at the turn nearest the
        seed (``wrap_toward``). Empty when none was found.

    Raises:
        RobotConfigError: For an unknown group or frame (a programming error, not a
            failed search).
        ValueError: When ``seed`` is not a full state vector.
    """
    joint_indices = robot.group(group).joint_indices
    fid = robot.frame_id(frame)
    rng = np.random.default_rng(0) if rng is None else rng
    model = robot.model
    data = model.createData()
    contiguous = len(joint_indices) and np.all(np.diff(joint_indices) == 1)
    cols: slice | NDArray[np.int64] = (
        slice(int(joint_indices[0]), int(joint_indices[-1]) + 1) if contiguous else joint_indices
    )
    lower, upper = robot.lower[cols].copy(), robot.upper[cols].copy()
    offset_inv = None if offset is None else offset.inverse()
    offset_adj = None if offset_inv is None else offset_inv.action
    if seed is not None and np.shape(seed) != (robot.nq,):
        raise ValueError(
            f"seed must be a full state vector of size {robot.nq}, got {np.shape(seed)}"
        )
    base = robot.neutral() if seed is None else robot.clip(np.asarray(seed, dtype=float))
    tolerances = (position_tolerance, rotation_tolerance)
    wrapped = np.intersect1d(wrapping_joints(robot), np.asarray(joint_indices, dtype=np.int64))

    solutions: list[FloatArray] = []
    deadline = time.perf_counter() + timeout
    attempts = 0
    q = base.copy()
    while len(solutions) < max_solutions:
        if attempts and time.perf_counter() > deadline:
            break
        if max_attempts is not None and attempts >= max_attempts:
            break
        if attempts:
            q = base.copy()
            q[cols] = rng.uniform(lower, upper)
        attempts += 1
        if not _descend(
            model,
            data,
            q,
            fid,
            target,
            offset_inv,
            offset_adj,
            cols,
            lower,
            upper,
            tolerances,
            deadline,
        ):
            continue
        wrap_toward(q, base, wrapped, robot.lower, robot.upper)
        if any(solution_distance(q, s) < min_solution_distance for s in solutions):
            continue
        candidate = q.copy()
        if is_valid is not None and not is_valid(candidate):
            continue
        solutions.append(candidate)
    return solutions


def _descend(
    model: pin.Model,
    data: pin.Data,
    q: FloatArray,
    fid: int,
    target: pin.SE3,
    offset_inv: pin.SE3 | None,
    offset_adj: FloatArray | None,
    cols: slice | NDArray[np.int64],
    lower: FloatArray,
    upper: FloatArray,
    tolerances: tuple[float, float],
    deadline: float,
) -> bool:
    """One LM attempt from ``q`` (updated in place); True when it reached the target."""
    position_tol, rotation_tol = tolerances
    position_sq, rotation_sq = position_tol * position_tol, rotation_tol * rotation_tol
    best = np.inf
    stalled = 0
    for iteration in range(_MAX_ITERATIONS):
        pin.computeJointJacobians(model, data, q)
        pose = pin.updateFramePlacement(model, data, fid)
        delta = pose.actInv(target) if offset_inv is None else offset_inv * pose.actInv(target)
        error = pin.log6(delta).vector
        offset, turn = delta.translation, error[3:]
        if offset @ offset < position_sq and turn @ turn < rotation_sq:  # norms, unrooted
            return True
        squared = error @ error
        if squared < 0.9 * best:
            best = squared
            stalled = 0
        else:
            stalled += 1
            if stalled > _STALL_ITERATIONS:
                return False
        if iteration % 16 == 15 and time.perf_counter() > deadline:
            return False
        jacobian = pin.getFrameJacobian(model, data, fid, _LOCAL)[:, cols]
        if offset_adj is not None:
            jacobian = offset_adj @ jacobian
        normal = jacobian @ jacobian.T
        normal[_DIAG6] += _DAMPING + _ERROR_DAMPING * squared
        step = jacobian.T @ eigenpy.LDLT(normal).solve(error)
        values = q[cols] + step
        np.minimum(values, upper, out=values)
        np.maximum(values, lower, out=values)
        q[cols] = values
    return False
