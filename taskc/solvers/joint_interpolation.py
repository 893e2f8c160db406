"""Straight-line motion in joint space (MTC ``JointInterpolationPlanner``).

The path from the start to the goal is split into equal steps so that no joint
moves more than ``max_step`` between waypoints; the start, every waypoint and
the goal are checked against the start scene for joint limits and collisions,
and the first problem ends planning with a message naming it (MTC: "Start
state is in collision!", "Waypoint is out of bounds!", ...; here with the
joint or the colliding pair). A pose goal is first turned into a joint goal by
IK (collision-free, within the path constraints).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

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
from taskc.solvers.pose_goal import plan_to_pose_by_ik
from taskc.solvers.state_checks import full_state, robot_of, state_problem
from taskc.spec.planners import JointInterpolationParams

#: Joint distance (rad or m, any joint) below which start and goal coincide.
SAME_STATE = 1e-6

#: IK time budget of a pose goal when the request has no time limit (s).


@dataclass(frozen=True)
class JointInterpolationSettings(PlannerSettings):
    """Settings of :class:`JointInterpolationSolver`.

    Attributes:
        max_step: Largest change of any joint between waypoints (rad or m).
        max_effort: Effort for the first and last waypoint (grippers); kept for
            the stages, not used in planning.
    """

    max_step: float = JointInterpolationParams.default("max_step")
    max_effort: float | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        if not self.max_step > 0:
            raise ValueError(f"max_step must be positive, got {self.max_step}")


class JointInterpolationSolver(Solver):
    """Linear interpolation in joint space with limit and collision checks on every waypoint."""

    kind = "joint_interpolation"
    settings: JointInterpolationSettings

    def __init__(self, settings: JointInterpolationSettings | None = None) -> None:
        super().__init__(settings or JointInterpolationSettings())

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
        """Interpolate from ``from_scene.q`` to the group's joints of ``to_state``."""
        t0 = time.perf_counter()
        robot = robot_of(from_scene)
        idx = np.asarray(robot.group(group).joint_indices)
        goal = np.array(from_scene.q, dtype=float)
        goal[idx] = full_state(robot, to_state)[idx]
        constraints = bind_constraints(path_constraints, from_scene, idx)
        start = np.array(from_scene.q, dtype=float)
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
        distance = float(np.abs(goal[idx] - start[idx]).max())
        steps = 1 if distance < SAME_STATE else math.ceil(distance / self.settings.max_step - 1e-9)
        fractions = np.arange(steps + 1, dtype=float) / steps
        path = start[idx] + (goal[idx] - start[idx]) * fractions[:, np.newaxis]
        path[-1] = goal[idx]
        q = start.copy()
        for k in range(1, steps):
            q[idx] = path[k]
            problem = state_problem(from_scene, q, idx) or constraint_problem(constraints, path[k])
            if problem:
                pairs = from_scene.colliding_pairs(q) if "collision" in problem else []
                return failure(
                    from_scene,
                    group,
                    f"waypoint {k} of {steps - 1} {problem}",
                    t0,
                    markers=pair_markers(pairs, q),
                )
        return finish_path(
            from_scene,
            group,
            path,
            self.settings,
            t0,
            fraction=1.0,
            constraints=constraints,
            max_waypoint_step=self.settings.max_step,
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
        """Solve IK for the pose (seeded by the start state), then interpolate to it."""
        return plan_to_pose_by_ik(
            self, from_scene, frame, offset, target, group, timeout_s, path_constraints, rng
        )
