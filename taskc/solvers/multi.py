"""Several solvers tried in order per request; the first success wins (MTC ``MultiPlanner``)."""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence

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
from taskc.solvers.finish import failure


class MultiSolver(Solver):
    """Try each solver in turn with the time left; return the first success or the last failure.

    Unlike a Fallbacks container, which exhausts one child before the next,
    this switches solvers per request.
    """

    kind = "multi"

    def __init__(self, solvers: Sequence[Solver], settings: PlannerSettings | None = None):
        super().__init__(settings)
        self.solvers = tuple(solvers)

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
        """Plan with each solver in turn until one succeeds."""
        return self._each(
            from_scene,
            group,
            timeout_s,
            lambda s, t: s.plan(from_scene, to_state, group, t, path_constraints, rng=rng),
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
        """Plan to the pose with each solver in turn until one succeeds."""
        return self._each(
            from_scene,
            group,
            timeout_s,
            lambda s, t: s.plan_to_pose(
                from_scene, frame, offset, target, group, t, path_constraints, rng=rng
            ),
        )

    def _each(
        self,
        scene: PlanningScene,
        group: str,
        timeout_s: float | None,
        call: Callable[[Solver, float | None], SolverResult],
    ) -> SolverResult:
        t0 = time.perf_counter()
        if not self.solvers:
            return failure(scene, group, "no planner specified", t0)
        limit = self.settings.effective_timeout(timeout_s)
        result: SolverResult | None = None
        for solver in self.solvers:
            remaining = limit - (time.perf_counter() - t0)
            if remaining <= 0:
                return failure(scene, group, "timeout", t0) if result is None else result
            result = call(solver, None if math.isinf(remaining) else remaining)
            if result.success:
                return result
        assert result is not None
        return result
