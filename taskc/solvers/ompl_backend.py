"""Robot-agnostic joint-space planning with OMPL's geometric planners."""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from taskc.solvers.joint_path import densify, validate_path_dense
from taskc.solvers.ompl_motion import CheckCounter, NumpyMotionValidator
from taskc.solvers.ompl_planners import (
    FIRST_SOLUTION_PLANNERS,
    THREADED_PLANNERS,
    PlannerParam,
    canonical_planner_name,
    make_planner,
)
from taskc.solvers.path_constraint import PathConstraint, make_ompl_constraint
from taskc.solvers.plan_inputs import check_goals, check_start, configuration, joint_bounds

FloatArray = NDArray[np.float64]
SimplifyMethod = Literal["shortcut", "full"]

#: Start and goal closer than this (joint-space L2) need no planning.
SAME_STATE_TOLERANCE = 1e-9

#: OMPL's default ``ConstrainedStateSpace`` delta, the largest manifold step.
_DEFAULT_CONSTRAINED_DELTA = 0.05


@dataclass(frozen=True)
class PlanStats:
    """What a planning call cost.

    Attributes:
        planning_time_s: Wall time of OMPL's ``solve``.
        simplify_time_s: Wall time of path simplification (0 when off).
        total_time_s: Wall time of the whole call, dense re-check included.
        validity_checks: Calls of ``is_valid`` (plus configurations passed to
            ``is_valid_batch``), the final dense re-check included.
        check_step: Joint-space (L2) distance between the states the motion
            validator checks: ``resolution`` × the joint box's diagonal.
        raw_states: Vertices of the planner's path before simplification.
        constraint_calls: Residual evaluations of the path constraint (0 without one).
        max_constraint_residual: Largest residual norm over the output path.
        deterministic: False when the result may depend on timing: a planner
            that optimizes until the timeout, a threaded planner, or
            simplification that ran out of its time budget.
    """

    planning_time_s: float = 0.0
    simplify_time_s: float = 0.0
    total_time_s: float = 0.0
    validity_checks: int = 0
    check_step: float = 0.0
    raw_states: int = 0
    constraint_calls: int = 0
    max_constraint_residual: float = 0.0
    deterministic: bool = True


@dataclass(frozen=True)
class PlanResult:
    """The outcome of :func:`plan_joint_path`; a failure is a value, not an exception.

    Attributes:
        path: Waypoints ``(N, dof)`` from the start to the reached goal, both
            exactly as given (two equal rows when the start already is a
            goal); None when planning failed.
        comment: Why planning failed, or notes on a success (skipped goals).
        goal_index: Index into ``goals`` of the goal the path reaches.
        planner: The OMPL planner that ran.
        status: OMPL's planner status ("Exact solution", "Timeout", ...), or
            the check that failed before planning.
        stats: Timings and counters.
    """

    path: FloatArray | None
    comment: str = ""
    goal_index: int | None = None
    planner: str = ""
    status: str = ""
    stats: PlanStats = field(default_factory=PlanStats)

    @property
    def success(self) -> bool:
        """Whether a path was found."""
        return self.path is not None


def plan_joint_path(
    start: ArrayLike,
    goals: Sequence[ArrayLike],
    lower: ArrayLike,
    upper: ArrayLike,
    is_valid: Callable[[FloatArray], bool],
    *,
    planner: str = "RRTConnect",
    timeout_s: float = 1.0,
    resolution: float = 0.002,
    max_check_step: float | None = None,
    simplify: bool = True,
    simplify_method: SimplifyMethod = "shortcut",
    simplify_timeout_s: float = 1.0,
    interpolate_max_step: float | None = None,
    dense_check_step: float | None = None,
    seed: int = 0,
    planner_params: Mapping[str, PlannerParam] | None = None,
    is_valid_batch: Callable[[FloatArray], ArrayLike] | None = None,
    constraint: PathConstraint | None = None,
    explain_invalid: Callable[[FloatArray], str] | None = None,
) -> PlanResult:
    """Plan a valid joint-space path from ``start`` to any of ``goals`` with OMPL.

    OMPL objects live only inside this call (no nanobind leak reports at exit);
    the path is copied to numpy. Motions are checked at an explicit, fine
    resolution, since OMPL's default (1 % of the space's extent) misses thin
    obstacles.

    Args:
        start: Start configuration, shape ``(dof,)``.
        goals: One or more goal configurations (a goal set, e.g. several IK
            solutions); the planner reaches whichever it can.
        lower: Lower joint bounds, shape ``(dof,)``.
        upper: Upper joint bounds, shape ``(dof,)``; strictly above ``lower``.
        is_valid: Validity of one configuration (e.g. collision-free); any
            truthy value counts, it is converted to ``bool`` for OMPL.
        planner: OMPL planner name (:data:`~taskc.solvers.ompl_planners.PLANNER_NAMES`).
        timeout_s: Planning time limit in seconds.
        resolution: OMPL's state validity checking resolution: a *fraction* of
            the joint box's diagonal ``norm(upper - lower)``, the largest
            joint-space (L2) step between checked states along a motion. 0.002
            is about 0.026 rad on a Panda.
        max_check_step: If given, motions are checked instead at exactly the
            points :func:`~taskc.solvers.joint_path.densify` puts on them with
            this joint step (infinity norm, rad or m), by a Python motion
            validator. Every point of ``densify(path, max_check_step)`` of the
            returned path has then been checked, so a dense re-check at this
            step agrees by construction.
        simplify: Shorten the path with OMPL's ``PathSimplifier``.
        simplify_method: ``"shortcut"``: ``reduceVertices`` then
            ``ropeShortcutPath``, bounded loops without a clock (on a Panda
            around a box about 3 ms, and nearly as short as ``"full"``);
            ``"full"``: ``PathSimplifier.simplify`` (shortcuts, collapsing,
            B-spline smoothing; about 30-50 ms), within ``simplify_timeout_s``.
            With a constraint, ``"shortcut"`` runs ``reduceVertices`` only
            (``ropeShortcutPath`` does not return in a ``ProjectedStateSpace``).
        simplify_timeout_s: Time budget of the ``"full"`` simplification. It
            normally ends well before; if it runs out, the result is not
            reproducible.
        interpolate_max_step: If given, insert linearly interpolated waypoints
            so that no joint moves more than this (rad or m) between waypoints.
            With a constraint, OMPL's geodesic interpolation runs first, so the
            points stay on the manifold.
        dense_check_step: If given, re-check the final path with
            :func:`~taskc.solvers.joint_path.validate_path_dense` at this joint
            step (infinity norm) and fail if any point is invalid.
        seed: Seed of OMPL's random number generator (``ou.RNG.setSeed``), so
            the same seed and inputs give the same path for planners that stop
            at their first solution (RRTConnect, RRT, KPIECE1, ...).
        planner_params: Planner parameters by name, e.g. ``{"range": 0.5}``;
            see :func:`~taskc.solvers.ompl_planners.make_planner`.
        is_valid_batch: Optional validity of many configurations at once,
            ``(M, dof) -> (M,) bool``. When given, a motion validator checks each
            edge with one call (interpolated in numpy at the same resolution,
            or at ``max_check_step``).
        constraint: Optional equality path constraint; planning then runs in
            OMPL's ``ProjectedStateSpace``, whose own motion validator checks
            each projected step of ``constraint.delta`` (``max_check_step`` and
            ``is_valid_batch`` are not used).
        explain_invalid: Optional description of why a configuration is
            invalid (e.g. the colliding pair), appended to start/goal comments.

    Returns:
        The path, or a failure with a comment such as "start state in collision"
        or "goal state 2 out of bounds: joint 3 = 3.2 > 2.9".

    Raises:
        ValueError: Inconsistent shapes, bounds or arguments (programming errors).
        PlannerConfigError: Unknown planner or planner parameter.
    """
    t_call = time.perf_counter()
    name = canonical_planner_name(planner)
    lo, hi = joint_bounds(lower, upper)
    dof = len(lo)
    q_start = configuration(start, dof, "start")
    q_goals = [configuration(g, dof, f"goal {i}") for i, g in enumerate(goals)]
    if not q_goals:
        raise ValueError("at least one goal is required")
    for label, value in (
        ("timeout_s", timeout_s),
        ("resolution", resolution),
        ("simplify_timeout_s", simplify_timeout_s),
        ("max_check_step", max_check_step),
        ("interpolate_max_step", interpolate_max_step),
        ("dense_check_step", dense_check_step),
    ):
        if value is not None and not value > 0:
            raise ValueError(f"{label} must be positive, got {value}")
    if simplify_method not in ("shortcut", "full"):
        raise ValueError(f"simplify_method must be 'shortcut' or 'full', got {simplify_method!r}")
    if constraint is not None and constraint.codim >= dof:
        raise ValueError(f"constraint co-dimension {constraint.codim} leaves no freedom in {dof}")

    counter = CheckCounter()

    def check(q: FloatArray) -> bool:
        counter.checks += 1
        return bool(is_valid(q))

    def failure(comment: str, status: str, outcome: _Outcome | None = None) -> PlanResult:
        done = outcome or _Outcome(None)
        stats = PlanStats(
            planning_time_s=done.planning_time_s,
            simplify_time_s=done.simplify_time_s,
            total_time_s=time.perf_counter() - t_call,
            validity_checks=counter.checks,
            check_step=done.check_step,
            raw_states=done.raw_states,
            constraint_calls=done.constraint_calls,
            deterministic=_reproducible(
                name, simplify_method, done.simplify_time_s, simplify_timeout_s
            ),
        )
        return PlanResult(None, comment, planner=name, status=status, stats=stats)

    problem = check_start(q_start, lo, hi, check, constraint, explain_invalid)
    if problem:
        return failure(problem, "invalid start")
    q_start = np.clip(q_start, lo, hi)
    usable, notes = check_goals(q_goals, lo, hi, check, constraint, explain_invalid)
    if not usable:
        return failure(
            "no valid goal: " + "; ".join(notes) if len(q_goals) > 1 else notes[0], "invalid goal"
        )
    for i in usable:
        q_goals[i] = np.clip(q_goals[i], lo, hi)
    note = "skipped " + "; ".join(notes) if notes else ""

    for i in usable:
        if np.linalg.norm(q_goals[i] - q_start) <= SAME_STATE_TOLERANCE:
            stats = PlanStats(
                total_time_s=time.perf_counter() - t_call, validity_checks=counter.checks
            )
            path = np.vstack([q_start, q_goals[i]])
            return PlanResult(path, _join(note, f"start is goal {i}"), i, name, "trivial", stats)

    _configure_logging()
    _seed_ompl(seed)
    outcome = _solve(
        q_start,
        q_goals,
        usable,
        lo,
        hi,
        check,
        name,
        timeout_s,
        resolution,
        max_check_step,
        simplify,
        simplify_method,
        simplify_timeout_s,
        planner_params,
        is_valid_batch,
        constraint,
        counter,
    )
    if outcome.path is None:
        return failure(outcome.comment, outcome.status, outcome)

    path = _drop_repeats(outcome.path)
    path[0] = q_start
    goal_index = min(usable, key=lambda i: float(np.linalg.norm(path[-1] - q_goals[i])))
    path[-1] = q_goals[goal_index]
    if interpolate_max_step is not None:
        path = densify(path, interpolate_max_step)
    if dense_check_step is not None:
        bad = validate_path_dense(path, check, dense_check_step)
        if bad is not None:
            q_bad = np.array2string(densify(path, dense_check_step)[bad], precision=4)
            return failure(
                f"path invalid under the dense re-check (step {dense_check_step:g}) at "
                f"point {bad}: {q_bad}",
                "dense check failed",
                outcome,
            )
    residual = 0.0
    if constraint is not None:
        residual = max(constraint.residual(q) for q in path)
    deterministic = _reproducible(
        name, simplify_method, outcome.simplify_time_s, simplify_timeout_s
    )
    stats = PlanStats(
        planning_time_s=outcome.planning_time_s,
        simplify_time_s=outcome.simplify_time_s,
        total_time_s=time.perf_counter() - t_call,
        validity_checks=counter.checks,
        check_step=outcome.check_step,
        raw_states=outcome.raw_states,
        constraint_calls=outcome.constraint_calls,
        max_constraint_residual=residual,
        deterministic=deterministic,
    )
    return PlanResult(path, note, goal_index, name, outcome.status, stats)


@dataclass
class _Outcome:
    path: FloatArray | None
    comment: str = ""
    status: str = ""
    planning_time_s: float = 0.0
    simplify_time_s: float = 0.0
    check_step: float = 0.0
    raw_states: int = 0
    constraint_calls: int = 0


def _solve(
    q_start: FloatArray,
    q_goals: list[FloatArray],
    usable: list[int],
    lo: FloatArray,
    hi: FloatArray,
    check: Callable[[FloatArray], bool],
    name: str,
    timeout_s: float,
    resolution: float,
    max_check_step: float | None,
    simplify: bool,
    simplify_method: SimplifyMethod,
    simplify_timeout_s: float,
    planner_params: Mapping[str, PlannerParam] | None,
    is_valid_batch: Callable[[FloatArray], ArrayLike] | None,
    constraint: PathConstraint | None,
    counter: CheckCounter,
) -> _Outcome:
    """Set up OMPL, solve, simplify and copy the path out; every OMPL object stays local."""
    dof = len(lo)
    space = ob.RealVectorStateSpace(dof)
    bounds = ob.RealVectorBounds(dof)
    for j in range(dof):
        bounds.setLow(j, float(lo[j]))
        bounds.setHigh(j, float(hi[j]))
    space.setBounds(bounds)
    check_step = resolution * float(np.linalg.norm(hi - lo))

    ompl_constraint = None
    if constraint is None:
        setup = og.SimpleSetup(space)
        si = setup.getSpaceInformation()
        read = _reader(dof, sliceable=True)
        space_for_states = space
    else:
        ompl_constraint = make_ompl_constraint(constraint, dof)
        css = ob.ProjectedStateSpace(space, ompl_constraint)
        delta = constraint.delta or min(_DEFAULT_CONSTRAINED_DELTA, check_step)
        css.setDelta(float(delta))
        si = ob.ConstrainedSpaceInformation(css)
        setup = og.SimpleSetup(si)
        read = _reader(dof, sliceable=False)
        space_for_states = css

    setup.setStateValidityChecker(lambda s: check(read(s)))
    si.setStateValidityCheckingResolution(float(resolution))
    validator = None
    if constraint is None and (is_valid_batch is not None or max_check_step is not None):
        validator = NumpyMotionValidator(
            si, dof, check_step, max_check_step, check, is_valid_batch, counter
        )
        si.setMotionValidator(validator)

    start_state = _state(space_for_states, q_start, constrained=constraint is not None)
    goal = ob.GoalStates(si)
    for i in usable:
        goal.addState(_state(space_for_states, q_goals[i], constrained=constraint is not None))
    setup.setStartState(start_state)
    setup.setGoal(goal)
    setup.setPlanner(make_planner(name, si, planner_params))

    t0 = time.perf_counter()
    status = setup.solve(float(timeout_s))
    planning_time = time.perf_counter() - t0
    outcome = _Outcome(
        None, status=str(status), planning_time_s=planning_time, check_step=check_step
    )
    if not (bool(status) and setup.haveExactSolutionPath()):
        goals = "the goal" if len(usable) == 1 else f"any of {len(usable)} goals"
        outcome.comment = f"{name} found no path to {goals} within {timeout_s:g} s ({status})"
    else:
        solution = setup.getSolutionPath()
        outcome.raw_states = int(solution.getStateCount())
        if simplify:
            t1 = time.perf_counter()
            if simplify_method == "full":
                setup.simplifySolution(float(simplify_timeout_s))
                solution = setup.getSolutionPath()
            else:
                simplifier = og.PathSimplifier(si)
                simplifier.reduceVertices(solution)
                if constraint is None:
                    # Hangs in a ProjectedStateSpace (OMPL 2.0.1); reduceVertices only there.
                    simplifier.ropeShortcutPath(solution)
                del simplifier
            outcome.simplify_time_s = time.perf_counter() - t1
        if constraint is not None:
            solution.interpolate()
        outcome.path = np.array([read(s) for s in solution.getStates()], dtype=float)
        del solution
    if ompl_constraint is not None:
        outcome.constraint_calls = ompl_constraint.function_calls
    del validator, setup, si
    return outcome


def _drop_repeats(path: FloatArray) -> FloatArray:
    """Remove consecutive repeated states, keeping the first and the last."""
    if len(path) < 3:
        return path
    keep = np.ones(len(path), dtype=bool)
    keep[1:-1] = np.linalg.norm(np.diff(path[:-1], axis=0), axis=1) > SAME_STATE_TOLERANCE
    return path[keep]


def _reader(dof: int, *, sliceable: bool) -> Callable[[Any], FloatArray]:
    if sliceable:
        return lambda s: np.array(s[0:dof], dtype=float)
    return lambda s: np.array([s[j] for j in range(dof)], dtype=float)


def _state(space: Any, q: FloatArray, *, constrained: bool) -> Any:
    state = space.allocState()
    if constrained:
        state.copy([float(v) for v in q])
    else:
        state[0 : len(q)] = [float(v) for v in q]
    return state


def _reproducible(
    planner: str, method: SimplifyMethod, simplify_time_s: float, simplify_timeout_s: float
) -> bool:
    """Whether the seed alone determines the result (no timing dependence)."""
    clocked = method == "full" and simplify_time_s >= 0.9 * simplify_timeout_s
    return planner in FIRST_SOLUTION_PLANNERS and planner not in THREADED_PLANNERS and not clocked


def _join(*parts: str) -> str:
    return "; ".join(p for p in parts if p)


def _configure_logging() -> None:
    """OMPL logs at DEBUG by default; keep it at WARN unless the user chose quieter."""
    if ou.getLogLevel().value < ou.LOG_WARN.value:
        ou.setLogLevel(ou.LOG_WARN)


def _seed_ompl(seed: int) -> None:
    """Re-seed OMPL's seed generator; every RNG allocated afterwards is reproducible.

    OMPL complains (at ERROR level) when re-seeding after its first RNG was
    created, yet it does re-seed the generator the later RNGs draw their seeds
    from, which is all a self-contained planning call needs; the message is
    silenced. OMPL seeds must be positive, so ``seed`` maps to ``seed mod (2³²−1) + 1``.
    """
    level = ou.getLogLevel()
    ou.setLogLevel(ou.LOG_NONE)
    try:
        ou.RNG.setSeed(int(seed) % (2**32 - 1) + 1)
    finally:
        ou.setLogLevel(level)
