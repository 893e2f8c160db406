"""Point-to-point motion in joint space with a trapezoidal profile (Pilz's ``PTP``).

All joints move along the straight joint-space line from the start to the goal
with one common time-optimal trapezoidal velocity profile
(:func:`~taskc.solvers.trapezoid.synchronized`) under the robot's velocity and
acceleration limits times the scaling factors: they start and stop together,
and the joint that needs longest sets the duration. The trajectory is sampled
from the profile (positions, velocities and accelerations exact, the switch
times included) and re-checked densely for collisions. A pose goal is first
turned into a joint goal by IK (collision-free), as Pilz does.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from taskc.robot.trajectory import JointTrajectory
from taskc.scene import PlanningScene
from taskc.solvers.base import (
    FloatArray,
    PathConstraints,
    PlannerSettings,
    RandomSource,
    Solver,
    SolverResult,
)
from taskc.solvers.constraints import bind_constraints, constraint_problem, full_state_problem
from taskc.solvers.dense_check import check_trajectory
from taskc.solvers.finish import (
    contact_markers,
    failure,
    pair_markers,
    speed_limited,
    with_constraints,
)
from taskc.solvers.pose_goal import plan_to_pose_by_ik
from taskc.solvers.state_checks import full_state, robot_of, state_problem
from taskc.solvers.trapezoid import Trapezoid, synchronized

#: IK time budget of a pose goal when the request has no time limit (s).


@dataclass(frozen=True)
class PtpSettings(PlannerSettings):
    """Settings of :class:`PtpSolver`.

    Attributes:
        sample_time: Largest time between two waypoints of the output, s (Pilz's
            ``sampling_time``; the profile's switch times are waypoints too).
    """

    sample_time: float = 0.01

    def __post_init__(self) -> None:
        super().__post_init__()
        if not self.sample_time > 0:
            raise ValueError(f"sample_time must be positive, got {self.sample_time}")


class PtpSolver(Solver):
    """Synchronized joint-space motion with a time-optimal trapezoidal profile."""

    kind = "ptp"
    settings: PtpSettings

    def __init__(self, settings: PtpSettings | None = None) -> None:
        super().__init__(settings or PtpSettings())

    def profile(self, from_scene: PlanningScene, goal: FloatArray, group: str) -> Trapezoid | None:
        """The common profile from ``from_scene.q`` to ``goal`` (None: no joint moves)."""
        robot = robot_of(from_scene)
        idx = np.asarray(robot.group(group).joint_indices)
        s = self.settings
        v_max = robot.velocity_limits[idx] * s.max_velocity_scaling_factor
        a_max = robot.acceleration_limits[idx] * s.max_acceleration_scaling_factor
        start = np.asarray(from_scene.q, dtype=float)
        return synchronized(goal[idx] - start[idx], v_max, a_max)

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
        """Move the group's joints to those of ``to_state`` along the trapezoidal profile."""
        t0 = time.perf_counter()
        robot = robot_of(from_scene)
        spec = robot.group(group)
        idx = np.asarray(spec.joint_indices)
        start = np.array(from_scene.q, dtype=float)
        goal = start.copy()
        goal[idx] = full_state(robot, to_state)[idx]
        constraints = bind_constraints(path_constraints, from_scene, idx)
        for label, q in (("start", start), ("goal", goal)):
            problem = state_problem(from_scene, q, idx) or constraint_problem(constraints, q[idx])
            if problem:
                pairs = from_scene.colliding_pairs(q) if "collision" in problem else []
                return failure(
                    from_scene,
                    group,
                    f"{label} state {problem}",
                    t0,
                    markers=pair_markers(pairs, q),
                )
        profile = self.profile(from_scene, goal, group)
        delta = goal[idx] - start[idx]
        if profile is None:
            times = np.zeros(1)
            positions = start[idx][None]
            velocities = accelerations = np.zeros_like(positions)
        else:
            times = profile.times(self.settings.sample_time)
            s, sd, sdd = profile.sample(times)
            positions = start[idx] + s[:, None] * delta
            positions[-1] = goal[idx]
            velocities = sd[:, None] * delta
            accelerations = sdd[:, None] * delta
        trajectory = speed_limited(
            robot,
            start,
            group,
            JointTrajectory(spec.joint_names, positions, times, velocities, accelerations),
            self.settings,
        )
        check = check_trajectory(
            from_scene,
            positions,
            idx,
            times=times,
            max_link_step=self.settings.max_link_step,
            extra=full_state_problem(constraints, idx),
        )
        trajectory = with_constraints(trajectory, constraints)
        duration = 0.0 if profile is None else profile.duration
        ok = check.ok
        return SolverResult(
            success=ok,
            trajectory=trajectory if ok else None,
            comment=f"PTP in {duration:.3g} s" if ok else f"PTP path failed: {check.comment}",
            group=group,
            joint_indices=idx,
            start_state=start,
            fraction=1.0 if ok else 0.0,
            markers=() if ok else contact_markers(check),
            planning_time_s=time.perf_counter() - t0,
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
        """Solve IK for the pose (seeded by the start state), then move there point to point."""
        return plan_to_pose_by_ik(
            self, from_scene, frame, offset, target, group, timeout_s, path_constraints, rng
        )
