"""Straight-line motion of a frame in Cartesian space (MTC ``CartesianPath``).

The frame's pose is interpolated from its start pose to the target: the
position linearly, the orientation by slerp (``R(s) = R₀ exp(s log(R₀ᵀ R₁))``),
in steps of at most ``step_size`` metres and ``rotation_step`` radians. Each
step is solved by IK seeded with the previous solution (one attempt, tight
tolerances, no random restarts) and checked for collisions and path
constraints.

Jumps in joint space are caught the way MoveIt's ``CartesianPrecision`` does
(it replaced the old ``jump_threshold``): between two solved steps the
joint-space midpoint must put the frame within ``translational`` metres and
``rotational`` radians of the line's midpoint; otherwise the interval is
halved (a new IK solution at its middle) until it is shorter than
``max_resolution`` (fraction of the path), and then the path stops there with
a "jump" comment. So every joint-space segment of the result stays within the
precision of the straight line at its middle, and IK branch flips cannot hide
between waypoints.

A failed step ends the path: the result carries the achieved fraction and the
partial trajectory; it is a success only if the fraction reaches
``min_fraction`` (MTC: "min_fraction not met. Achieved: x"). A joint-space goal
becomes the pose of ``ik_frame`` (default: the group's tip link) at the goal.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from taskc.robot.ik import solve_ik
from taskc.robot.model import RobotModel
from taskc.scene import PlanningScene
from taskc.solvers.base import (
    FloatArray,
    PathConstraints,
    PlannerSettings,
    RandomSource,
    Solver,
    SolverResult,
)
from taskc.solvers.constraints import bind_constraints, constraint_problem
from taskc.solvers.finish import failure, finish_path, pair_markers
from taskc.solvers.frames import resolve_frame
from taskc.solvers.reach import reach_weights
from taskc.solvers.state_checks import full_state, robot_of, state_problem
from taskc.spec.planners import CartesianParams, CartesianPrecision

#: IK tolerances of each step (m, rad): far below the precision.
IK_POSITION_TOLERANCE = 1e-5
IK_ROTATION_TOLERANCE = 1e-4


@dataclass(frozen=True)
class CartesianSettings(PlannerSettings):
    """Settings of :class:`CartesianSolver` (MTC ``CartesianPath`` and MoveIt's defaults).

    Attributes:
        step_size: Largest translation of the frame between waypoints (m).
        rotation_step: Largest rotation of the frame between waypoints (rad);
            default 0.1, so a point 10 cm from the frame moves about ``step_size``.
        translational_precision: Largest distance (m) of a joint-space
            segment's midpoint from the line.
        rotational_precision: Largest rotation error (rad) there.
        max_resolution: Shortest interval (fraction of the path) that is
            subdivided to meet the precision; below it, a jump.
        min_fraction: Fraction of the path that must be achieved for success.
        ik_frame: The frame moved for a joint-space goal (default: the group's tip link).
    """

    step_size: float = CartesianParams.default("step_size")
    rotation_step: float = 0.1
    translational_precision: float = CartesianPrecision.default("translational")
    rotational_precision: float = CartesianPrecision.default("rotational")
    max_resolution: float = CartesianPrecision.default("max_resolution")
    min_fraction: float = CartesianParams.default("min_fraction")
    ik_frame: str | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        for name in (
            "step_size",
            "rotation_step",
            "translational_precision",
            "rotational_precision",
            "max_resolution",
        ):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be positive, got {getattr(self, name)}")
        if not 0.0 <= self.min_fraction <= 1.0:
            raise ValueError(f"min_fraction must be in [0, 1], got {self.min_fraction}")


class CartesianSolver(Solver):
    """Straight-line interpolation of a frame's pose, with IK per step."""

    kind = "cartesian"
    settings: CartesianSettings

    def __init__(self, settings: CartesianSettings | None = None) -> None:
        super().__init__(settings or CartesianSettings())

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
        """Move ``ik_frame`` in a straight line to its pose at ``to_state``."""
        robot = robot_of(from_scene)
        spec = robot.group(group)
        frame = self.settings.ik_frame or spec.tip_link
        if frame is None:
            return failure(
                from_scene,
                group,
                f"group '{group}' has no tip link: give the Cartesian planner an ik_frame",
                time.perf_counter(),
            )
        target = robot.fk(full_state(robot, to_state), frame)
        return self.plan_to_pose(
            from_scene, frame, None, target, group, timeout_s, path_constraints, rng=rng
        )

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
        """Move ``frame · offset`` in a straight line to ``target`` (world)."""
        t0 = time.perf_counter()
        robot = robot_of(from_scene)
        idx = np.asarray(robot.group(group).joint_indices)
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
        line = _Line(robot.fk(start, link) * link_offset, target)
        s = self.settings
        steps = max(
            1,
            math.ceil(line.length / s.step_size - 1e-9),
            math.ceil(line.angle / s.rotation_step - 1e-9),
        )
        limit = s.effective_timeout(timeout_s)

        def check(q: FloatArray) -> str:
            return state_problem(from_scene, q, idx) or constraint_problem(constraints, q[idx])

        walker = _Walker(robot, group, link, link_offset, line, s, check, t0 + limit)
        path, fraction, reason, bad = walker.walk(start, steps)
        if fraction >= s.min_fraction - 1e-9:
            success, comment = True, f"achieved fraction: {fraction:.3g}"
        else:
            success = False
            comment = f"min_fraction not met. Achieved: {fraction:.3g} ({reason})"
        markers = pair_markers(from_scene.colliding_pairs(bad), bad) if bad is not None else ()
        if len(path) < 2:
            return failure(from_scene, group, comment, t0, markers=markers)
        weights = reach_weights(from_scene)[idx]
        tolerance = 0.5 * s.translational_precision / float(weights.sum())
        return finish_path(
            from_scene,
            group,
            np.array(path),
            s,
            t0,
            success=success,
            comment=comment,
            fraction=fraction,
            path_tolerance=tolerance,
            markers=markers,
            constraints=constraints,
        )


class _Line:
    """The straight line from pose ``a`` to pose ``b``: linear position, slerped rotation."""

    def __init__(self, a: pin.SE3, b: pin.SE3) -> None:
        self.a = pin.SE3(a)
        self.b = pin.SE3(b)
        self.delta = np.asarray(b.translation - a.translation)
        self.omega = np.asarray(pin.log3(a.rotation.T @ b.rotation))
        self.length = float(np.linalg.norm(self.delta))
        self.angle = float(np.linalg.norm(self.omega))

    def at(self, s: float) -> pin.SE3:
        """The pose at path fraction ``s`` in [0, 1]."""
        if s >= 1.0:
            return pin.SE3(self.b)
        rotation = self.a.rotation @ pin.exp3(s * self.omega)
        return pin.SE3(rotation, self.a.translation + s * self.delta)


class _Walker:
    """Walks the line step by step; subdivides where a segment leaves the precision."""

    def __init__(
        self,
        robot: RobotModel,
        group: str,
        link: str,
        offset: pin.SE3,
        line: _Line,
        settings: CartesianSettings,
        check: Callable[[FloatArray], str],
        deadline: float,
    ) -> None:
        self.robot = robot
        self.group = group
        self.link = link
        self.offset = offset
        self.line = line
        self.settings = settings
        self.check = check
        self.deadline = deadline
        self.idx = np.asarray(robot.group(group).joint_indices)
        self._data = robot.model.createData()
        self._fid = robot.frame_id(link)

    def walk(
        self, start: FloatArray, steps: int
    ) -> tuple[list[FloatArray], float, str, FloatArray | None]:
        """Waypoints (group positions), achieved fraction, why it stopped, the bad state."""
        q = start
        path = [start[self.idx].copy()]
        s_prev = 0.0
        for k in range(1, steps + 1):
            if time.perf_counter() > self.deadline:
                return path, s_prev, f"timeout at step {k} of {steps}", None
            s = k / steps
            q_next = self._ik(self.line.at(s), q)
            if q_next is None:
                return path, s_prev, f"no IK solution at step {k} of {steps}", None
            problem = self.check(q_next)
            if problem:
                return path, s_prev, f"step {k} of {steps} {problem}", q_next
            inner, stop = self._refine(q, q_next, s_prev, s)
            path.extend(p[self.idx] for p in inner)
            if stop:
                return path, stop[0], stop[1], stop[2]
            q, s_prev = q_next, s
        return path, 1.0, "", None

    def _refine(
        self, qa: FloatArray, qb: FloatArray, sa: float, sb: float
    ) -> tuple[list[FloatArray], tuple[float, str, FloatArray | None] | None]:
        """States after ``qa`` up to ``qb`` so that every segment meets the precision.

        Returns the states (``qb`` last) and, if the interval cannot be made
        precise, ``(fraction reached, reason, bad state)``.
        """
        s = self.settings
        mid = 0.5 * (sa + sb)
        expected = self.line.at(mid)
        q_mid = 0.5 * (qa + qb)
        if self._close(q_mid, expected):
            return [qb], None
        if sb - sa < s.max_resolution:
            return [], (sa, f"joint-space jump near fraction {sa:.3g}", None)
        if time.perf_counter() > self.deadline:
            return [], (sa, f"timeout near fraction {sa:.3g}", None)
        q_fix = self._ik(expected, q_mid)
        if q_fix is None:
            return [], (sa, f"joint-space jump near fraction {sa:.3g} (no IK in between)", None)
        problem = self.check(q_fix)
        if problem:
            return [], (sa, f"at fraction {mid:.3g} the state {problem}", q_fix)
        first, stop = self._refine(qa, q_fix, sa, mid)
        if stop:
            return first, stop
        second, stop = self._refine(q_fix, qb, mid, sb)
        if stop:
            return [*first, *second], (stop[0], stop[1], stop[2])
        return [*first, *second], None

    def _close(self, q: FloatArray, expected: pin.SE3) -> bool:
        model = self.robot.model
        pin.forwardKinematics(model, self._data, q)
        pose = pin.updateFramePlacement(model, self._data, self._fid) * self.offset
        position_error = float(np.linalg.norm(pose.translation - expected.translation))
        rotation_error = float(np.linalg.norm(pin.log3(expected.rotation.T @ pose.rotation)))
        return (
            position_error <= self.settings.translational_precision
            and rotation_error <= self.settings.rotational_precision
        )

    def _ik(self, pose: pin.SE3, seed: FloatArray) -> FloatArray | None:
        solutions = solve_ik(
            self.robot,
            self.group,
            self.link,
            pose,
            offset=self.offset,
            seed=seed,
            max_attempts=1,
            timeout=1.0,
            position_tolerance=IK_POSITION_TOLERANCE,
            rotation_tolerance=IK_ROTATION_TOLERANCE,
        )
        return solutions[0] if solutions else None
