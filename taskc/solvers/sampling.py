"""Sampling-based planning with OMPL (MTC ``PipelinePlanner`` with the ompl pipeline).

Plans in the group's joint space with :func:`~taskc.solvers.ompl_backend.plan_joint_path`:
the planner by name (RRTConnect by default), every edge validated with one
batched collision call at an explicit fine resolution (OMPL's default misses
thin obstacles), the path shortened by :mod:`taskc.solvers.shortcut` (or OMPL's
simplifier), then timed and re-checked densely (:mod:`taskc.solvers.finish`).
A pose goal becomes a goal *set*: several collision-free IK solutions (the
start state as the first seed, then seeds from the request's generator), of
which the planner reaches whichever it can.

Orientation path constraints (MoveIt's per-axis
:class:`~taskc.solvers.constraints.OrientationTolerances`, or an axis cone
:class:`~taskc.solvers.constraints.OrientationConstraint`) are planned in one of
two ways. *Rejection*: the validity checker treats a state that violates a
constraint as invalid. *Projection*: OMPL's
``ProjectedStateSpace`` with a dead-zone residual
(:mod:`taskc.solvers.cone_residual`) pulls every sample and motion step into
the tolerances. Measured on the Panda keeping the hand pointing down around a
box (``bench/bench_planning.py --constraints``): at 0.15 rad rejection is about
5× faster (the projection runs Newton steps through Python callbacks); at 0.1
rad and below projection finds paths where rejection finds none.
``constraint_method="auto"`` (the default) picks by the tightest tolerance
(:data:`PROJECTION_BELOW`). Either way every state of the returned trajectory
is checked against the constraints.

A path that fails the dense re-check (a collision between the planner's
checked states) is not accepted: planning is repeated with the next seed, half
the resolution and half the shortcut step while time remains.
"""

from __future__ import annotations

import math
import time
from collections import OrderedDict
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np
import pinocchio as pin
from ompl import base as ob

from taskc.robot.ik import solve_ik
from taskc.scene import PlanningScene
from taskc.solvers.base import (
    FloatArray,
    PathConstraints,
    PlannerSettings,
    RandomSource,
    Solver,
    SolverResult,
    as_generator,
)
from taskc.solvers.cone_residual import cone_constraint
from taskc.solvers.constraints import (
    BoundPathConstraint,
    bind_constraints,
    constraint_problem,
)
from taskc.solvers.dense_check import bisection_order
from taskc.solvers.finish import failure, finish_path, pair_markers
from taskc.solvers.frames import resolve_frame
from taskc.solvers.ompl_backend import plan_joint_path
from taskc.solvers.ompl_planners import PlannerParam, canonical_planner_name, make_planner
from taskc.solvers.padding import padded_scene
from taskc.solvers.path_constraint import PathConstraint
from taskc.solvers.reach import reach_weights
from taskc.solvers.shortcut import shortcut_path
from taskc.solvers.state_checks import full_state, pairs_text, robot_of, state_problem
from taskc.spec.planners import OMPL_DEFAULT, OmplPlanner

ConstraintMethod = Literal["auto", "projection", "rejection"]
Simplifier = Literal["taskc", "ompl"]

#: Time limit of a request when neither the stage nor the planner sets one (s).
DEFAULT_TIMEOUT_S = 1.0

#: ``constraint_method="auto"`` projects when a tolerance is below this (rad).
#: Measured on the Panda (hand pointing down, around a box, 4 problems each, a
#: cone): 0.03 rad, rejection 0/4 solved, projection 3/4; 0.06 rad, 3/4 either
#: way; 0.15 rad, rejection 10/10 (median 0.11 s), projection 9/10 (median
#: 0.62 s). MTC's constrained.py demo (a held box level within 0.1 rad about x
#: and y, around a sphere): rejection 0/3 within 5 s, projection 9/10, median
#: 0.65 s (machine at load 10).
PROJECTION_BELOW = 0.15

#: Fractions of ``padding`` tried in turn: the first at which the start and
#: every goal are still collision-free is planned with (none: no padding).
PADDING_STEPS = (1.0, 0.4, 0.2)

#: Attempts after a path failed the dense re-check, each at half the resolution and
#: half the shortcut step.
MAX_REPLANS = 3


@dataclass(frozen=True)
class OmplSettings(PlannerSettings):
    """Settings of :class:`OmplSolver`.

    Attributes:
        planner: OMPL planner name (``ompl_planners.PLANNER_NAMES``; MoveIt's
            ``RRTConnectkConfigDefault`` is accepted).
        planner_params: Planner parameters by name, e.g. ``{"range": 0.5}``.
        resolution: OMPL's motion-check resolution, a fraction of the joint
            box's diagonal (0.008 ≈ 0.1 rad on the Panda arm). Coarse on
            purpose: the planner's checks only guide the search; what is
            returned passes the dense re-check (``max_link_step``), and a path
            that fails it is planned again at half the resolution. At 0.002
            the planner's checks were a third of a Panda request's collision
            checks and never caught what the re-check then found (40 problems
            around a box, docs/performance.md).
        simplify: Shortcut and smooth the path.
        simplify_timeout_s: Time budget of the simplification.
        num_planning_attempts: Independent attempts (seeds); the shortest path wins.
        max_goal_states: IK solutions used as the goal set of a pose goal.
        ik_attempts: IK attempts (the start state, then random seeds) for the
            goal set of a pose goal; a count, not a time, so that the same seed
            gives the same goal set.
        ik_timeout_s: Time cap of that IK (reached only on a slow machine).
        constraint_method: How orientation path constraints are planned:
            ``"rejection"`` (states that violate one are invalid),
            ``"projection"`` (OMPL's ``ProjectedStateSpace``), or ``"auto"``:
            projection when a tolerance is below :data:`PROJECTION_BELOW` rad,
            else rejection.
        simplifier: ``"taskc"`` (:mod:`taskc.solvers.shortcut`, batched checks)
            or ``"ompl"`` (OMPL's ``PathSimplifier``).
        shortcut_link_step: Largest robot-point motion (m) between the states
            a candidate shortcut is checked at; coarser than ``max_link_step``
            because the dense re-check follows (a miss means a re-plan, with
            half this step). At 0.08 instead of 0.04 a Panda request around a
            box costs 1.2 ms (9 %) less, its paths are no longer, and neither
            those 100 requests nor the example tasks (3 seeds, 10 solutions
            each) had one more re-plan (docs/performance.md, 2026-12-22).
        shortcut_attempts: Random shortcut attempts of the ``"taskc"`` simplifier.
        padding: World objects are inflated by this much (m) while planning
            (:mod:`taskc.solvers.padding`); by less (:data:`PADDING_STEPS`),
            or not at all, when the start or a goal would then collide. The
            dense re-check uses the true scene.
    """

    planner: str = OMPL_DEFAULT
    planner_params: Mapping[str, PlannerParam] = field(default_factory=dict)
    resolution: float = 0.008
    simplify: bool = OmplPlanner.default("simplify")
    simplify_timeout_s: float = 0.5
    num_planning_attempts: int = OmplPlanner.default("num_planning_attempts")
    max_goal_states: int = 4
    ik_attempts: int = 40
    ik_timeout_s: float = 0.5
    constraint_method: ConstraintMethod = "auto"
    simplifier: Simplifier = "taskc"
    shortcut_link_step: float = 0.08
    shortcut_attempts: int = 25
    padding: float = 0.005

    def __post_init__(self) -> None:
        super().__post_init__()
        object.__setattr__(self, "planner", canonical_planner_name(self.planner))
        object.__setattr__(self, "planner_params", dict(self.planner_params))
        if self.planner_params:
            _validate_params(self.planner, self.planner_params)
        for name in ("resolution", "simplify_timeout_s", "ik_timeout_s", "shortcut_link_step"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be positive, got {getattr(self, name)}")
        for name in ("num_planning_attempts", "max_goal_states", "ik_attempts"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be at least 1, got {getattr(self, name)}")
        if not self.padding >= 0:
            raise ValueError(f"padding must be >= 0, got {self.padding}")
        if self.shortcut_attempts < 0:
            raise ValueError(f"shortcut_attempts must be >= 0, got {self.shortcut_attempts}")
        if self.simplifier not in ("taskc", "ompl"):
            raise ValueError(f"simplifier must be 'taskc' or 'ompl', got {self.simplifier!r}")
        if self.constraint_method not in ("auto", "projection", "rejection"):
            raise ValueError(
                f"constraint_method must be 'auto', 'projection' or 'rejection', got "
                f"{self.constraint_method!r}"
            )


class OmplSolver(Solver):
    """OMPL geometric planning in a group's joint space."""

    kind = "ompl"
    settings: OmplSettings

    def __init__(self, settings: OmplSettings | None = None) -> None:
        super().__init__(settings or OmplSettings())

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
        """Plan from ``from_scene.q`` to the group's joints of ``to_state``."""
        robot = robot_of(from_scene)
        goal = np.array(from_scene.q, dtype=float)
        idx = np.asarray(robot.group(group).joint_indices)
        goal[idx] = full_state(robot, to_state)[idx]
        return self._plan(from_scene, [goal], group, timeout_s, path_constraints, rng, "")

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
        """Plan to a goal set: collision-free IK solutions for ``frame · offset`` at ``target``."""
        t0 = time.perf_counter()
        robot = robot_of(from_scene)
        idx = np.asarray(robot.group(group).joint_indices)
        link, link_offset = resolve_frame(from_scene, frame, offset)
        constraints = bind_constraints(path_constraints, from_scene, idx)
        generator = as_generator(rng)
        limit = self._limit(timeout_s)
        ik_timeout = min(self.settings.ik_timeout_s, 0.5 * limit)

        def acceptable(q: FloatArray) -> bool:
            return from_scene.is_valid(q) and not constraint_problem(constraints, q[idx])

        goals = solve_ik(
            robot,
            group,
            link,
            target,
            offset=link_offset,
            seed=np.array(from_scene.q, dtype=float),
            rng=generator,
            is_valid=acceptable,
            max_solutions=self.settings.max_goal_states,
            timeout=ik_timeout,
            max_attempts=self.settings.ik_attempts,
        )
        if not goals:
            return failure(
                from_scene,
                group,
                f"no collision-free IK solution for '{frame}' at the target pose "
                f"in {self.settings.ik_attempts} attempts",
                t0,
            )
        remaining = max(limit - (time.perf_counter() - t0), 1e-3)
        note = f"goal set of {len(goals)} IK solutions"
        result = self._plan(from_scene, goals, group, remaining, path_constraints, generator, note)
        return replace(result, planning_time_s=time.perf_counter() - t0)

    # ------------------------------------------------------------------ internals

    def _limit(self, timeout_s: float | None) -> float:
        limit = self.settings.effective_timeout(timeout_s)
        return DEFAULT_TIMEOUT_S if math.isinf(limit) else limit

    def _plan(
        self,
        scene: PlanningScene,
        goals: list[FloatArray],
        group: str,
        timeout_s: float | None,
        path_constraints: PathConstraints | None,
        rng: RandomSource,
        note: str,
    ) -> SolverResult:
        t0 = time.perf_counter()
        s = self.settings
        robot = robot_of(scene)
        idx = np.asarray(robot.group(group).joint_indices)
        constraints = bind_constraints(path_constraints, scene, idx)
        start = np.array(scene.q, dtype=float)
        problem = state_problem(scene, start, idx) or constraint_problem(constraints, start[idx])
        if problem:
            pairs = scene.colliding_pairs(start) if "collision" in problem else []
            return failure(
                scene, group, f"start state {problem}", t0, markers=pair_markers(pairs, start)
            )
        usable = []
        problems = []
        for i, goal in enumerate(goals):
            problem = state_problem(scene, goal, idx) or constraint_problem(constraints, goal[idx])
            if problem:
                label = "goal state" if len(goals) == 1 else f"goal state {i}"
                problems.append(f"{label} {problem}")
            else:
                usable.append(goal[idx])
        if not usable:
            return failure(scene, group, "; ".join(problems), t0)

        limit = self._limit(timeout_s)
        deadline = t0 + limit
        base_seed = _seed(rng)
        planning_scene = _planning_scene(scene, s.padding, start, usable, group)
        valid = _validity(planning_scene, idx, constraints)
        batch = _batch_validity(planning_scene, idx, constraints)
        projection = _projection(constraints) if _projects(s, constraints) else None
        weights = reach_weights(scene)[idx]
        own_simplifier = s.simplify and s.simplifier == "taskc"

        def explain(q_group: FloatArray) -> str:
            q = start.copy()
            q[idx] = q_group
            return pairs_text(scene.colliding_pairs(q))

        best: SolverResult | None = None
        last_failure = ""
        resolution = s.resolution
        shortcut_step = s.shortcut_link_step
        attempt = 0
        replans = 0
        while attempt < s.num_planning_attempts:
            remaining = deadline - time.perf_counter()
            if remaining <= 0:
                last_failure = last_failure or f"timeout after {limit:g} s"
                break
            seed = base_seed + attempt + 1000 * replans
            planned = plan_joint_path(
                start[idx],
                usable,
                robot.lower[idx],
                robot.upper[idx],
                valid,
                planner=s.planner,
                timeout_s=remaining,
                resolution=resolution,
                simplify=s.simplify and not own_simplifier,
                simplify_timeout_s=min(s.simplify_timeout_s, max(remaining, 1e-3)),
                seed=seed,
                planner_params=s.planner_params,
                is_valid_batch=_edge_validity(batch) if projection is None else None,
                constraint=projection,
                explain_invalid=explain,
            )
            if planned.path is None:
                last_failure = planned.comment
                attempt += 1
                continue
            path = planned.path
            if own_simplifier:
                path = shortcut_path(
                    path,
                    batch,
                    weights,
                    shortcut_step,
                    np.random.default_rng(seed),
                    attempts=s.shortcut_attempts,
                    time_budget_s=s.simplify_timeout_s,
                )
            result = finish_path(
                scene, group, path, s, t0, comment=note, fraction=1.0, constraints=constraints
            )
            if not result.success:
                last_failure = result.comment
                if replans < MAX_REPLANS and time.perf_counter() < deadline:
                    replans += 1
                    resolution *= 0.5
                    shortcut_step *= 0.5
                    continue
                attempt += 1
                continue
            if best is None or _length(result) < _length(best):
                best = result
            attempt += 1
        if best is not None:
            return replace(best, planning_time_s=time.perf_counter() - t0)
        return failure(scene, group, last_failure or "planning failed", t0)


def _validate_params(planner: str, params: Mapping[str, PlannerParam]) -> None:
    """Apply ``params`` to a throw-away planner, so that bad names and values fail early.

    Raises:
        PlannerConfigError: Unknown parameter (closest match named) or invalid value.
    """
    space = ob.RealVectorStateSpace(1)
    bounds = ob.RealVectorBounds(1)
    bounds.setLow(0, 0.0)
    bounds.setHigh(0, 1.0)
    space.setBounds(bounds)
    si = ob.SpaceInformation(space)
    planner_object = make_planner(planner, si, params)
    del planner_object, si, space


def _seed(rng: RandomSource) -> int:
    if isinstance(rng, np.random.Generator):
        return int(rng.integers(0, 2**31 - 1))
    return 0 if rng is None else int(rng)


def _length(result: SolverResult) -> float:
    assert result.trajectory is not None
    return result.trajectory.path_length()


def _validity(
    scene: PlanningScene, idx: np.ndarray, constraints: list[BoundPathConstraint]
) -> Callable[[FloatArray], bool]:
    buffer = np.array(scene.q, dtype=float)
    is_valid = scene.is_valid

    if not constraints:

        def valid(q_group: FloatArray) -> bool:
            buffer[idx] = q_group
            return is_valid(buffer)

        return valid

    def valid_constrained(q_group: FloatArray) -> bool:
        if not all(c.satisfied(q_group) for c in constraints):
            return False
        buffer[idx] = q_group
        return is_valid(buffer)

    return valid_constrained


def _batch_validity(
    scene: PlanningScene, idx: np.ndarray, constraints: list[BoundPathConstraint]
) -> Callable[[FloatArray], bool]:
    """Whether every row of a ``(M, dof)`` array of group states is valid: one collision call.

    The rows are checked midpoint first (:func:`~taskc.solvers.dense_check.bisection_order`)
    and the call stops at the first collision.
    """
    base = np.array(scene.q, dtype=float)

    def all_valid(points: FloatArray) -> bool:
        if not len(points):
            return True
        if constraints and not all(c.satisfied(q) for q in points for c in constraints):
            return False
        full = np.repeat(base[np.newaxis, :], len(points), axis=0)
        full[:, idx] = points[bisection_order(len(points))]
        return scene.all_valid(full)

    return all_valid


def _edge_validity(all_valid: Callable[[FloatArray], bool]) -> Callable[[FloatArray], FloatArray]:
    """The backend's ``is_valid_batch`` from a conjunction.

    The backend's motion validator only uses ``all(...)`` of the answer, so every
    row gets the verdict of the whole edge (and the check stops at the first
    collision).
    """

    def batch(points: FloatArray) -> FloatArray:
        return np.full(len(points), all_valid(points), dtype=bool)

    return batch


def _planning_scene(
    scene: PlanningScene,
    padding: float,
    start: FloatArray,
    goals: list[FloatArray],
    group: str,
) -> PlanningScene:
    """The scene padded as much as the start and every goal allow (see :data:`PADDING_STEPS`)."""
    robot = robot_of(scene)
    spec = robot.group(group)
    idx = np.asarray(spec.joint_indices)
    q = start.copy()
    for fraction in PADDING_STEPS:
        padded = _padded(scene, padding * fraction, spec.links)
        if padded is scene:
            return scene
        valid = True
        for group_state in [start[idx], *goals]:
            q[idx] = group_state
            if not padded.is_valid(q):
                valid = False
                break
        if valid:
            return padded
    return scene


#: Padded scenes kept by :func:`_padded` (the requests of one task use a few).
PADDED_CACHE_SIZE = 8

_padded_cache: OrderedDict[tuple[object, ...], PlanningScene | None] = OrderedDict()


def _padded(scene: PlanningScene, padding: float, links: tuple[str, ...]) -> PlanningScene:
    """``padded_scene(scene, padding, links)``, built once per geometry and reused.

    A padded scene depends on the robot, the objects, the attached objects,
    the ACM, the padding and the links, not on the state; building it (and its
    collision pair decisions) took a few per cent of a Panda request. Scenes
    are immutable and share these parts, so the key is their identity; the
    key holds them, so an id is not reused while its entry lives.
    """
    parts = (scene.robot, scene.objects, scene.attached, scene.acm)
    key = (*(_Identity(part) for part in parts), padding, tuple(links))
    if key in _padded_cache:
        _padded_cache.move_to_end(key)
        padded = _padded_cache[key]
        return scene if padded is None else padded.with_state(scene.q)
    # Returned as it is, so that its first query computes the pair decisions that
    # every later ``with_state`` of it shares.
    built = padded_scene(scene, padding, links)
    _padded_cache[key] = None if built is scene else built
    while len(_padded_cache) > PADDED_CACHE_SIZE:
        _padded_cache.popitem(last=False)
    return built


class _Identity:
    """A dictionary key that compares its object by identity."""

    __slots__ = ("value",)

    def __init__(self, value: object) -> None:
        self.value = value

    def __hash__(self) -> int:
        return id(self.value)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, _Identity) and other.value is self.value


def _projects(settings: OmplSettings, constraints: list[BoundPathConstraint]) -> bool:
    if not constraints or settings.constraint_method == "rejection":
        return False
    if sum(c.codim for c in constraints) == 0:
        return False
    if settings.constraint_method == "projection":
        return True
    return min(c.tightest for c in constraints) < PROJECTION_BELOW


def _projection(constraints: list[BoundPathConstraint]) -> PathConstraint | None:
    """One dead-zone residual for all orientation constraints (zero where all hold)."""
    return cone_constraint(constraints) if constraints else None
