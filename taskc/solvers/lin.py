"""Straight Cartesian line with a trapezoidal profile (Pilz's ``LIN``).

The frame moves on the straight line from its start pose to the target
(position linear, rotation about one fixed axis), its path parameter
following a time-optimal trapezoidal profile
(:class:`~taskc.solvers.trapezoid.Trapezoid`) under the Cartesian limits
``max_trans_vel`` / ``max_trans_acc`` (m/s, m/s²) and ``max_rot_vel`` /
``max_rot_acc`` (rad/s, rad/s²), each times the scaling factors (as Pilz
scales its ``cartesian_limits``). The line is sampled every ``sample_time``
and each sample solved by Newton steps on the frame's Jacobian, seeded by
the previous sample (so the joints move continuously); joint velocities and
accelerations are the finite differences of those positions. Where the
joints would exceed their own limits, the whole motion is slowed uniformly
until they do not (Pilz fails instead), and a joint-space jump (a
singularity, more than :data:`MAX_SLOWDOWN` times too fast) fails. The
trajectory is re-checked densely for collisions.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from taskc.robot.model import RobotModel
from taskc.robot.trajectory import JointTrajectory
from taskc.scene import PlanningScene
from taskc.solvers.base import (
    FloatArray,
    IntArray,
    PathConstraints,
    PlannerSettings,
    RandomSource,
    Solver,
    SolverResult,
)
from taskc.solvers.constraints import (
    BoundPathConstraint,
    bind_constraints,
    constraint_problem,
    full_state_problem,
)
from taskc.solvers.dense_check import check_trajectory
from taskc.solvers.finish import (
    contact_markers,
    failure,
    pair_markers,
    speed_limited,
    with_constraints,
)
from taskc.solvers.frames import resolve_frame
from taskc.solvers.state_checks import full_state, robot_of, state_problem
from taskc.solvers.trapezoid import Trapezoid

#: A slowdown beyond this factor means the joints jump (a singularity): the line fails.
MAX_SLOWDOWN = 20.0

#: Pose error (m, rad) at which a sample's Newton iteration stops.
IK_TOLERANCE = 1e-10

#: Newton iterations per sample at most.
IK_ITERATIONS = 50


@dataclass(frozen=True)
class LinSettings(PlannerSettings):
    """Settings of :class:`LinSolver` (Pilz's ``cartesian_limits.yaml`` defaults).

    Attributes:
        max_trans_vel: Largest translational speed of the frame, m/s.
        max_trans_acc: Largest translational acceleration, m/s².
        max_rot_vel: Largest rotational speed, rad/s.
        max_rot_acc: Largest rotational acceleration, rad/s² (Pilz derives it as
            ``max_trans_acc / max_trans_vel * max_rot_vel``).
        sample_time: Time between two samples of the line, s.
        ik_frame: The frame moved for a joint goal (default: the group's tip link).
    """

    max_trans_vel: float = 1.0
    max_trans_acc: float = 2.25
    max_rot_vel: float = 1.57
    max_rot_acc: float = 3.5325
    sample_time: float = 0.01
    ik_frame: str | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in ("max_trans_vel", "max_trans_acc", "max_rot_vel", "max_rot_acc"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be positive, got {getattr(self, name)}")
        if not self.sample_time > 0:
            raise ValueError(f"sample_time must be positive, got {self.sample_time}")


class LinSolver(Solver):
    """A frame on a straight line with a trapezoidal profile under Cartesian limits."""

    kind = "lin"
    settings: LinSettings

    def __init__(self, settings: LinSettings | None = None) -> None:
        super().__init__(settings or LinSettings())

    def profile(self, length: float, angle: float) -> Trapezoid | None:
        """The profile of a line ``length`` m long turning ``angle`` rad (None: no motion)."""
        s = self.settings
        v_scale, a_scale = s.max_velocity_scaling_factor, s.max_acceleration_scaling_factor
        speeds, accelerations = [], []
        if length > 1e-12:
            speeds.append(s.max_trans_vel * v_scale / length)
            accelerations.append(s.max_trans_acc * a_scale / length)
        if angle > 1e-12:
            speeds.append(s.max_rot_vel * v_scale / angle)
            accelerations.append(s.max_rot_acc * a_scale / angle)
        if not speeds:
            return None
        return Trapezoid.time_optimal(min(speeds), min(accelerations))

    def plan(
        self,
        from_scene: PlanningScene,
        to_state: FloatArray,
        group: str,
        timeout_s: float | None = None,
        path_constraints: PathConstraints | None = None,
        *,
        rng: RandomSource = None,
    ) -> SolverResult:
        """Move ``ik_frame`` (default: the tip link) on a line to its pose at ``to_state``."""
        robot = robot_of(from_scene)
        frame = self.settings.ik_frame or robot.group(group).tip_link
        if frame is None:
            return failure(
                from_scene,
                group,
                f"group '{group}' has no tip link: give the lin planner an ik_frame",
                time.perf_counter(),
            )
        goal = full_state(robot, to_state)
        target = robot.fk(goal, frame)
        return self._plan_line(from_scene, frame, None, target, group, path_constraints, goal)

    def plan_to_pose(
        self,
        from_scene: PlanningScene,
        frame: str,
        offset: pin.SE3 | None,
        target: pin.SE3,
        group: str,
        timeout_s: float | None = None,
        path_constraints: PathConstraints | None = None,
        *,
        rng: RandomSource = None,
    ) -> SolverResult:
        """Move ``frame · offset`` on the straight line to ``target`` (world)."""
        return self._plan_line(from_scene, frame, offset, target, group, path_constraints, None)

    def _plan_line(
        self,
        from_scene: PlanningScene,
        frame: str,
        offset: pin.SE3 | None,
        target: pin.SE3,
        group: str,
        path_constraints: PathConstraints | None,
        goal: FloatArray | None,
    ) -> SolverResult:
        """The line to ``target``; with a joint ``goal``, the joints drift towards it.

        The redundant joints (the null space of the frame's Jacobian) follow the
        joint-space line to ``goal``, so a joint goal is reached exactly where
        the arm can (the goal is a solution of the last sample's pose).
        """
        t0 = time.perf_counter()
        robot = robot_of(from_scene)
        spec = robot.group(group)
        idx = np.asarray(spec.joint_indices)
        link, link_offset = resolve_frame(from_scene, frame, offset)
        constraints = bind_constraints(path_constraints, from_scene, idx)
        start = np.array(from_scene.q, dtype=float)
        problem = state_problem(from_scene, start, idx) or constraint_problem(
            constraints, start[idx]
        )
        if problem:
            pairs = from_scene.colliding_pairs(start) if "collision" in problem else []
            return failure(
                from_scene, group, f"start state {problem}", t0, markers=pair_markers(pairs, start)
            )
        begin = robot.fk(start, link) * link_offset
        turn = pin.log3(begin.rotation.T @ target.rotation)
        shift = target.translation - begin.translation
        profile = self.profile(float(np.linalg.norm(shift)), float(np.linalg.norm(turn)))
        if profile is None:
            times = np.zeros(1)
            positions = start[idx][None]
        else:
            times = profile.times(self.settings.sample_time)
            positions = np.empty((len(times), len(idx)))
            q = start.copy()
            for k, s in enumerate(profile.sample(times)[0]):
                pose = pin.SE3(begin.rotation @ pin.exp3(s * turn), begin.translation + s * shift)
                reference = None if goal is None else start + s * (goal - start)
                solved = _newton(robot, q, idx, link, link_offset, pose, reference)
                if solved is None:
                    return failure(
                        from_scene, group, f"LIN: no IK at {s:.0%} of the line (unreachable)", t0
                    )
                q = solved
                positions[k] = q[idx]
        return self._finish(from_scene, group, idx, times, positions, constraints, t0)

    def _finish(
        self,
        scene: PlanningScene,
        group: str,
        idx: IntArray,
        times: FloatArray,
        positions: FloatArray,
        constraints: list[BoundPathConstraint],
        t0: float,
    ) -> SolverResult:
        robot = robot_of(scene)
        s = self.settings
        limits = (
            robot.velocity_limits[idx] * s.max_velocity_scaling_factor,
            robot.acceleration_limits[idx] * s.max_acceleration_scaling_factor,
        )
        for k in range(len(positions)):
            problem = state_problem(scene, _full(scene, idx, positions[k]), idx)
            if "out of bounds" in problem:
                return failure(scene, group, f"LIN: waypoint {k} {problem}", t0)
        velocities, accelerations = _derivatives(times, positions)
        slowdown = _slowdown(times, positions, velocities, accelerations, *limits)
        if slowdown > MAX_SLOWDOWN:
            return failure(
                scene, group, "LIN: the joints jump along the line (near a singularity)", t0
            )
        if slowdown > 1.0:
            times = times * slowdown
            velocities = velocities / slowdown
            accelerations = accelerations / slowdown**2
        trajectory = speed_limited(
            robot,
            np.array(scene.q, dtype=float),
            group,
            JointTrajectory(
                robot.group(group).joint_names, positions, times, velocities, accelerations
            ),
            s,
        )
        times = np.asarray(trajectory.times)
        check = check_trajectory(
            scene,
            positions,
            idx,
            times=times,
            max_link_step=s.max_link_step,
            extra=full_state_problem(constraints, idx),
        )
        trajectory = with_constraints(trajectory, constraints)
        slower = f", slowed {slowdown:.3g}x for the joint limits" if slowdown > 1.0 else ""
        return SolverResult(
            success=check.ok,
            trajectory=trajectory if check.ok else None,
            comment=(
                f"LIN in {float(times[-1]):.3g} s{slower}"
                if check.ok
                else f"LIN path failed: {check.comment}"
            ),
            group=group,
            joint_indices=idx,
            start_state=np.array(scene.q, dtype=float),
            fraction=1.0 if check.ok else 0.0,
            markers=() if check.ok else contact_markers(check),
            planning_time_s=time.perf_counter() - t0,
        )


def _full(scene: PlanningScene, idx: IntArray, values: FloatArray) -> FloatArray:
    q = np.array(scene.q, dtype=float)
    q[idx] = values
    return q


def _newton(
    robot: RobotModel,
    seed: FloatArray,
    idx: IntArray,
    link: str,
    offset: pin.SE3,
    target: pin.SE3,
    reference: FloatArray | None = None,
) -> FloatArray | None:
    """The state near ``seed`` where ``link · offset`` is at ``target`` (None: not found).

    Minimal-norm Newton steps (damped least squares) from the previous sample,
    so that consecutive samples differ by the smallest joint motion; with a
    ``reference`` state, each step also moves the redundant joints (the
    Jacobian's null space) towards it.
    """
    q = np.array(seed, dtype=float)
    for _ in range(IK_ITERATIONS):
        error = pin.log6((robot.fk(q, link) * offset).actInv(target)).vector
        J = robot.jacobian(q, link, offset=offset, group=None)[:, idx]
        pinv = J.T @ np.linalg.inv(J @ J.T + 1e-12 * np.eye(6))
        drift = np.zeros(len(idx))
        if reference is not None:
            drift = (np.eye(len(idx)) - pinv @ J) @ (reference[idx] - q[idx])
        if float(np.linalg.norm(error)) < IK_TOLERANCE and float(np.linalg.norm(drift)) < 1e-9:
            return q
        q[idx] += pinv @ error + drift
    error = pin.log6((robot.fk(q, link) * offset).actInv(target)).vector
    return q if float(np.linalg.norm(error)) < IK_TOLERANCE else None


def _derivatives(times: FloatArray, positions: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Velocities and accelerations by finite differences; at rest at both ends."""
    if len(times) < 3:
        zeros = np.zeros_like(positions)
        return zeros, zeros.copy()
    velocities = np.gradient(positions, times, axis=0)
    velocities[[0, -1]] = 0.0
    accelerations = np.gradient(velocities, times, axis=0)
    return velocities, accelerations


def _slowdown(
    times: FloatArray,
    positions: FloatArray,
    velocities: FloatArray,
    accelerations: FloatArray,
    v_max: FloatArray,
    a_max: FloatArray,
) -> float:
    """The uniform time scaling (≥ 1) that brings every joint within its limits.

    Scaling time by ``k`` divides velocities by ``k`` and accelerations by
    ``k²``; the measures are the stored values and those implied by the
    positions (mean velocities, mean accelerations between stored velocities,
    second divided differences), as ``taskc check`` computes them.
    """
    if len(times) < 2:
        return 1.0
    dt = np.diff(times)[:, None]
    speed = [np.abs(velocities), np.abs(np.diff(positions, axis=0)) / dt]
    accel = [np.abs(accelerations), np.abs(np.diff(velocities, axis=0)) / dt]
    if len(times) >= 3:
        left, right = dt[:-1], dt[1:]
        slope = np.diff(positions, axis=0) / dt
        accel.append(np.abs(2.0 * np.diff(slope, axis=0) / (left + right)))
    v_ratio = max(float(np.max(m / v_max)) for m in speed)
    a_ratio = max(float(np.max(m / a_max)) for m in accel)
    return max(1.0, v_ratio, float(np.sqrt(a_ratio)))
