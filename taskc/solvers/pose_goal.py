"""Pose goals for joint-space solvers: solve IK for the pose, then plan to that state."""

from __future__ import annotations

import math
import time
from dataclasses import replace
from typing import Protocol

import numpy as np
import pinocchio as pin

from taskc.robot.ik import solve_ik
from taskc.robot.model import FloatArray
from taskc.scene import PlanningScene
from taskc.solvers.base import (
    PathConstraints,
    PlannerSettings,
    RandomSource,
    SolverResult,
    as_generator,
)
from taskc.solvers.constraints import bind_constraints, constraint_problem
from taskc.solvers.finish import failure
from taskc.solvers.frames import resolve_frame
from taskc.solvers.state_checks import robot_of

__all__ = ["IK_TIMEOUT_S", "plan_to_pose_by_ik"]

IK_TIMEOUT_S = 0.1
"""IK time limit (s) for a pose goal when neither the stage nor the planner sets one."""


class JointSpaceSolver(Protocol):
    """A solver that plans to a joint state (joint interpolation, ptp)."""

    @property
    def settings(self) -> PlannerSettings: ...

    def plan(
        self,
        from_scene: PlanningScene,
        to_state: FloatArray,
        group: str,
        timeout_s: float | None = None,
        path_constraints: PathConstraints | None = None,
        *,
        rng: RandomSource = None,
    ) -> SolverResult: ...


def plan_to_pose_by_ik(
    solver: JointSpaceSolver,
    from_scene: PlanningScene,
    frame: str,
    offset: pin.SE3 | None,
    target: pin.SE3,
    group: str,
    timeout_s: float | None,
    path_constraints: PathConstraints | None,
    rng: RandomSource,
) -> SolverResult:
    """Solve IK for the pose (seeded by the start state), then ``solver.plan`` to it."""
    t0 = time.perf_counter()
    robot = robot_of(from_scene)
    idx = np.asarray(robot.group(group).joint_indices)
    link, link_offset = resolve_frame(from_scene, frame, offset)
    constraints = bind_constraints(path_constraints, from_scene, idx)
    limit = solver.settings.effective_timeout(timeout_s)
    ik_timeout = IK_TIMEOUT_S if math.isinf(limit) else limit

    def acceptable(q: FloatArray) -> bool:
        return from_scene.is_valid(q) and not constraint_problem(constraints, q[idx])

    solutions = solve_ik(
        robot,
        group,
        link,
        target,
        offset=link_offset,
        seed=np.array(from_scene.q, dtype=float),
        rng=as_generator(rng),
        is_valid=acceptable,
        timeout=ik_timeout,
    )
    if not solutions:
        return failure(
            from_scene,
            group,
            f"IK failed for the pose target of '{frame}': no collision-free solution "
            f"within {ik_timeout:g} s",
            t0,
        )
    result = solver.plan(from_scene, solutions[0], group, timeout_s, path_constraints, rng=rng)
    return replace(result, planning_time_s=time.perf_counter() - t0)
