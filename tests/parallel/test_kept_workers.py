"""A task keeps its idle worker processes from one ``plan(jobs=N)`` to the next."""

from __future__ import annotations

import pickle
from pathlib import Path

import pytest

import taskc
from tests.parallel.processes import alive
from tests.parallel.test_parallel_tasks import _untimed_copy

pytestmark = pytest.mark.slow


def _costs(result: taskc.PlanResult) -> list[float]:
    return [s.cost for s in result.solutions]


def test_later_plans_reuse_the_workers_and_find_the_serial_solutions(tmp_path: Path) -> None:
    task = taskc.load(_untimed_copy("pick_place.yaml", tmp_path))
    serial = {seed: _costs(task.plan(3, seed=seed, jobs=1)) for seed in (1, 2)}
    assert task._workers is None  # a serial plan starts none
    try:
        first = task.plan(3, seed=1, jobs=2)
        workers = task._workers
        assert workers is not None
        awaited = workers.worker_pids[0]
        second = task.plan(3, seed=2, jobs=2)
        assert task._workers is workers
        assert workers.worker_pids[0] == awaited  # the same process, warm
        assert len(workers.worker_pids) == 3
        again = task.plan(3, seed=1, jobs=2)
    finally:
        pids = task._workers.worker_pids if task._workers is not None else []
        task.close()
    assert _costs(first) == serial[1]
    assert _costs(second) == serial[2]
    assert _costs(again) == serial[1]
    assert pids and not any(alive(pid) for pid in pids)
    assert task._workers is None


def test_another_number_of_workers_replaces_them(tmp_path: Path) -> None:
    task = taskc.load(_untimed_copy("pick_place.yaml", tmp_path))
    try:
        task.plan(1, seed=1, jobs=2)
        assert task._workers is not None
        before = task._workers.worker_pids
        task.plan(1, seed=1, jobs=3)
        after = task._workers.worker_pids
    finally:
        task.close()
    assert len(after) == 4
    assert not set(before) & set(after)
    assert not any(alive(pid) for pid in before)


def test_a_timeout_ends_the_busy_workers_and_the_next_plan_still_finds_the_solutions(
    tmp_path: Path,
) -> None:
    task = taskc.load(_untimed_copy("pick_place.yaml", tmp_path))
    serial = _costs(task.plan(2, seed=4, jobs=1))
    try:
        # Exhaustive pick_place has thousands of solutions: 1 s always cuts it
        # short, usually after some solutions ("solved", yet a timeout).
        cut = task.plan(0, seed=4, timeout=1.0, jobs=2)
        assert cut.status in ("timed out", "solved")
        workers = task._workers
        assert workers is not None
        # Guesses are always in flight mid-search: the busy workers were ended.
        assert len(workers.worker_pids) < 3
        assert all(not w.in_flight for w in workers._workers)
        result = task.plan(2, seed=4, jobs=2)
    finally:
        task.close()
    assert _costs(result) == serial


def test_a_task_with_workers_pickles_without_them(tmp_path: Path) -> None:
    task = taskc.load(_untimed_copy("pick_place.yaml", tmp_path))
    try:
        task.plan(1, seed=1, jobs=2)
        copy = pickle.loads(pickle.dumps(task))
    finally:
        task.close()
    assert copy == task
    assert copy._workers is None


def test_dropping_the_task_ends_its_workers(tmp_path: Path) -> None:
    import gc

    task = taskc.load(_untimed_copy("pick_place.yaml", tmp_path))
    result = task.plan(1, seed=1, jobs=2)
    assert task._workers is not None
    pids = task._workers.worker_pids
    assert pids and all(alive(pid) for pid in pids)
    del task, result
    gc.collect()
    assert not any(alive(pid) for pid in pids)
