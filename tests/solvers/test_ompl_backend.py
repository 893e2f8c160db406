import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest
from ompl import geometric as og
from ompl import util as ou
from toy_world import (
    CAGE_CENTER,
    GOAL,
    LOWER,
    START,
    UPPER,
    is_valid,
    is_valid_batch,
    is_valid_true,
)

from taskc.errors import TaskcError
from taskc.solvers.joint_path import validate_path_dense
from taskc.solvers.ompl_backend import plan_joint_path
from taskc.solvers.ompl_planners import (
    FIRST_SOLUTION_PLANNERS,
    PLANNER_NAMES,
    PlannerConfigError,
    is_planner_class,
    parameter_names,
)


def plan(**kwargs):
    args = {"start": START, "goals": [GOAL], "lower": LOWER, "upper": UPPER, "is_valid": is_valid}
    args.update(kwargs)
    return plan_joint_path(**args)


def assert_dense_valid(path: np.ndarray) -> None:
    assert validate_path_dense(path, is_valid_true, 0.001) is None


@pytest.mark.parametrize("seed", range(4))
def test_path_found_around_the_wall_and_densely_valid(seed):
    result = plan(seed=seed)
    assert result.success, result.comment
    assert np.array_equal(result.path[0], START) and np.array_equal(result.path[-1], GOAL)
    assert result.goal_index == 0 and result.status == "Exact solution"
    assert result.path[:, 1].max() > 0.8  # it went over the wall
    assert_dense_valid(result.path)
    assert result.stats.validity_checks > 0 and result.stats.deterministic
    assert result.stats.check_step == pytest.approx(0.002 * np.sqrt(2))


def test_max_check_step_makes_the_dense_recheck_agree_by_construction():
    for seed in range(3):
        coarse = plan(seed=seed, max_check_step=0.02, dense_check_step=0.02)
        assert coarse.success, coarse.comment
        assert validate_path_dense(coarse.path, is_valid, 0.02) is None
        # Half the check step (L2) below the padding: the true obstacle is never touched.
        fine = plan(seed=seed, max_check_step=0.006)
        assert_dense_valid(fine.path)


def test_batched_motion_validator():
    result = plan(seed=1, is_valid_batch=is_valid_batch)
    assert result.success, result.comment
    assert_dense_valid(result.path)


def path_length(path: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())


def test_simplification_shortens_the_path():
    for seed in range(3):
        raw = plan(seed=seed, simplify=False)
        shortcut = plan(seed=seed)
        full = plan(seed=seed, simplify_method="full")
        assert shortcut.stats.raw_states == raw.stats.raw_states
        for result in (shortcut, full):
            assert_dense_valid(result.path)
            assert path_length(result.path) <= path_length(raw.path) + 1e-9
            assert result.stats.deterministic
    with pytest.raises(ValueError, match="simplify_method"):
        plan(simplify_method="smooth")


def test_interpolation_bounds_the_joint_step():
    result = plan(seed=2, interpolate_max_step=0.01)
    assert np.abs(np.diff(result.path, axis=0)).max() <= 0.01 + 1e-12
    assert_dense_valid(result.path)


def test_same_seed_same_path_different_seed_different_path():
    first = plan(seed=7).path
    other = [plan(seed=s).path for s in (8, 9, 10)]
    again = plan(seed=7).path
    assert np.array_equal(first, again)
    assert any(p.shape != first.shape or not np.array_equal(p, first) for p in other)


def test_same_seed_same_path_in_a_fresh_process_and_no_leak_reports():
    script = textwrap.dedent(
        """
        import numpy as np, sys
        sys.path.insert(0, "tests/solvers")
        from toy_world import GOAL, LOWER, START, UPPER, is_valid
        from taskc.solvers.ompl_backend import plan_joint_path
        r = plan_joint_path(START, [GOAL], LOWER, UPPER, is_valid, seed=7)
        print(repr(r.path.tolist()))
        """
    )
    done = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=60, check=True
    )
    assert "nanobind" not in done.stderr and "leaked" not in done.stderr, done.stderr
    assert done.stderr.strip() == ""
    fresh = np.array(eval(done.stdout))
    assert np.array_equal(fresh, plan(seed=7).path)


def test_start_in_collision_is_a_failure_with_a_comment():
    result = plan(start=[0.5, 0.5], explain_invalid=lambda q: "point - wall")
    assert not result.success and result.path is None
    assert result.comment == "start state in collision: point - wall"
    assert plan(start=[0.5, 0.5]).comment == "start state in collision"


def test_start_and_goal_out_of_bounds():
    assert plan(start=[1.5, 0.1]).comment == "start state out of bounds: joint 0 = 1.5 > 1"
    assert plan(goals=[[0.9, -0.2]]).comment == "goal state out of bounds: joint 1 = -0.2 < 0"


def test_goal_set_skips_invalid_goals():
    goals = [[0.5, 0.5], [0.9, 1.3], GOAL]
    result = plan(goals=goals, seed=3)
    assert result.success and result.goal_index == 2
    assert np.array_equal(result.path[-1], GOAL)
    assert result.comment == (
        "skipped goal state 0 in collision; goal state 1 out of bounds: joint 1 = 1.3 > 1"
    )
    failed = plan(goals=goals[:2])
    assert failed.comment == (
        "no valid goal: goal state 0 in collision; goal state 1 out of bounds: joint 1 = 1.3 > 1"
    )


def test_goal_set_reaches_the_reachable_goal():
    def caged(q: np.ndarray) -> bool:
        return is_valid(q, cage=True)

    goals = [CAGE_CENTER, [0.9, 0.2], [0.8, 0.05]]
    for seed in range(3):
        result = plan(goals=goals, is_valid=caged, seed=seed, timeout_s=0.5)
        assert result.success, result.comment
        assert result.goal_index in (1, 2)
        assert np.array_equal(result.path[-1], goals[result.goal_index])


def test_unreachable_goal_fails_within_the_timeout():
    def caged(q: np.ndarray) -> bool:
        return is_valid(q, cage=True)

    t0 = time.perf_counter()
    result = plan(goals=[CAGE_CENTER], is_valid=caged, timeout_s=0.2)
    elapsed = time.perf_counter() - t0
    assert not result.success
    assert result.comment.startswith("RRTConnect found no path to the goal within 0.2 s")
    assert 0.2 <= elapsed < 0.6


def test_optimizing_planner_respects_the_timeout():
    t0 = time.perf_counter()
    result = plan(planner="RRTstar", timeout_s=0.15)
    assert time.perf_counter() - t0 < 0.15 + 0.3
    assert result.success and result.stats.planning_time_s == pytest.approx(0.15, abs=0.05)
    assert not result.stats.deterministic


def test_start_equals_goal_is_trivial():
    result = plan(goals=[START])
    assert result.success and result.status == "trivial" and len(result.path) == 2


def test_unknown_planner_names_the_closest_match():
    with pytest.raises(PlannerConfigError) as info:
        plan(planner="RRTconect")
    assert isinstance(info.value, TaskcError)
    message = str(info.value)
    assert message.startswith("unknown planner 'RRTconect' (did you mean 'RRTConnect'?)")
    assert "BITstar" in message and "PRM" in message


def test_planner_parameters_by_name():
    assert plan(planner="RRTConnect", planner_params={"range": 0.05}, seed=1).success
    assert plan(planner="RRT", planner_params={"goal_bias": 0.2, "range": 0.1}, seed=1).success
    with pytest.raises(PlannerConfigError, match="did you mean 'range'"):
        plan(planner_params={"rnage": 0.1})
    with pytest.raises(PlannerConfigError, match="invalid value"):
        plan(planner_params={"range": "far"})
    assert "goal_bias" in parameter_names("RRT")


def test_planner_names_match_the_bindings():
    exposed = {n for n in dir(og) if is_planner_class(getattr(og, n))}
    assert set(PLANNER_NAMES) == exposed


@pytest.mark.parametrize("name", PLANNER_NAMES)
def test_every_planner_solves_the_toy_problem(name):
    # Optimizing planners use the whole budget; the others stop at a solution.
    timeout = 2.0 if name in FIRST_SOLUTION_PLANNERS else 0.5
    result = plan(planner=name, timeout_s=timeout, seed=1)
    assert result.success, result.comment
    assert_dense_valid(result.path)


def test_ompl_log_level_is_warn_or_quieter():
    plan(seed=0)
    assert ou.getLogLevel().value >= ou.LOG_WARN.value


def test_bad_arguments_raise():
    with pytest.raises(ValueError, match="2 values for 3 joints"):
        plan_joint_path([0, 0], [[1, 1, 1]], [0, 0, 0], [1, 1, 1], is_valid)
    with pytest.raises(ValueError, match="upper > lower"):
        plan(upper=[1.0, 0.0])
    with pytest.raises(ValueError, match="at least one goal"):
        plan(goals=[])
