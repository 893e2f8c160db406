"""ProcessExecutor on robot-free trees: the same solutions as the serial search, for any N."""

from __future__ import annotations

import hashlib
import os
import signal
import time
from collections.abc import Callable
from typing import Any

import pytest

from taskc.core import (
    Alternatives,
    Connecting,
    Fallbacks,
    Generator,
    InterfaceState,
    PropagatingEitherWay,
    SerialContainer,
    SubTrajectory,
    Task,
)
from taskc.core.flags import Direction
from taskc.parallel import ProcessExecutor
from tests.parallel.processes import alive


def _h(*parts: object) -> int:
    """A stable hash of the parts (never Python's salted ``hash``)."""
    return int.from_bytes(hashlib.sha256(repr(parts).encode()).digest()[:4], "little")


class Numbers(Generator):
    """Spawns the integers ``0..n-1`` as scenes, cost ``i % 3``."""

    def __init__(self, name: str, n: int) -> None:
        super().__init__(name)
        self.n = n
        self.i = 0

    def reset(self) -> None:
        super().reset()
        self.i = 0

    def can_compute(self) -> bool:
        return self.i < self.n

    def compute(self) -> None:
        self.spawn(InterfaceState(self.i), float(self.i % 3))
        self.i += 1


class PureStep(PropagatingEitherWay):
    """Maps scene ``x`` to ``f(x)`` (1–2 results, some failing); a pure, slow-ish job."""

    parallel_safe = True

    def __init__(self, name: str, salt: int, direction: Direction | None = None) -> None:
        super().__init__(name, direction)
        self.salt = salt

    def _results(self, x: int) -> list[tuple[int, float]]:
        h = _h(self.salt, x)
        time.sleep((h % 7) / 1000.0)  # uneven durations: replies come back out of order
        if h % 5 == 0:
            return []
        return [(x * 10 + k, float((h >> (4 * k)) % 11)) for k in range(1 + h % 2)]

    def compute_forward(self, start: InterfaceState) -> None:
        results = self._results(start.scene)
        if not results:
            self.send_forward(
                start, start.copy(), SubTrajectory.failure(f"no step from {start.scene}")
            )
        for value, cost in results:
            self.send_forward(start, InterfaceState(value), SubTrajectory(("fw", value), cost))

    def compute_backward(self, end: InterfaceState) -> None:
        results = self._results(end.scene)
        if not results:
            self.silent_failure()
        for value, cost in results:
            self.send_backward(InterfaceState(value), end, SubTrajectory(("bw", value), cost))


class PureConnect(Connecting):
    """Connects scenes ``a`` and ``b`` at cost ``|a - b| % 13``; fails for some pairs."""

    parallel_safe = True

    def compute_pair(self, start: InterfaceState, end: InterfaceState) -> None:
        a, b = start.scene, end.scene
        time.sleep((_h(a, b) % 5) / 1000.0)
        if _h(a, b) % 4 == 0:
            solution = SubTrajectory.failure(f"cannot connect {a} and {b}")
        else:
            solution = SubTrajectory(("conn", a, b), float(abs(a - b) % 13))
        self.connect_states(start, end, solution)

    def compatible(self, start: InterfaceState, end: InterfaceState) -> bool:
        return True


def _pick_place_like() -> Task:
    fw = Direction.FORWARD
    bw = Direction.BACKWARD
    return Task(
        "t",
        [
            Numbers("start", 4),
            PureStep("approach", 1, fw),
            PureConnect("transit"),
            PureStep("reach", 2, bw),
            SerialContainer(
                "grasp", [Numbers("grasps", 5), PureStep("lift", 3, fw), PureStep("retreat", 4, fw)]
            ),
        ],
    )


def _with_alternatives() -> Task:
    fw = Direction.FORWARD
    return Task(
        "t",
        [
            Numbers("start", 5),
            Alternatives(
                "alts", [PureStep("a", 5, fw), PureStep("b", 6, fw), PureStep("c", 7, fw)]
            ),
            Fallbacks("fall", [PureStep("x", 8, fw), PureStep("y", 9, fw)]),
        ],
    )


def _pruned() -> Task:
    task = _pick_place_like()
    task.pruning = True
    return task


TREES: dict[str, Callable[[], Task]] = {
    "serial with connect": _pick_place_like,
    "alternatives and fallbacks": _with_alternatives,
    "pruning": _pruned,
}


def _describe(task: Task) -> list[tuple[float, list[object]]]:
    """Each solution's cost and its trajectories in order."""
    return [(s.cost, [sub.trajectory for sub in s.sub_trajectories()]) for s in task.solutions]


def _plan(make: Callable[[], Task], jobs: int, max_solutions: int = 0) -> Task:
    task = make()
    if jobs == 1:
        task.plan(max_solutions)
        return task
    with ProcessExecutor(task, None, jobs) as executor:
        task.plan(max_solutions)
    assert executor.jobs_remote > 0
    return task


@pytest.mark.parametrize("tree", sorted(TREES))
@pytest.mark.parametrize("jobs", [2, 3])
def test_exhaustive_search_finds_the_serial_solutions(tree: str, jobs: int) -> None:
    serial = _plan(TREES[tree], 1)
    parallel = _plan(TREES[tree], jobs)
    assert serial.num_solutions > 3
    assert _describe(parallel) == _describe(serial)
    assert [len(s.failures) for s in parallel.stages()] == [
        len(s.failures) for s in serial.stages()
    ]
    assert [s.num_failures for s in parallel.stages()] == [s.num_failures for s in serial.stages()]


def test_max_solutions_gives_the_serial_first_solutions() -> None:
    serial = _plan(_pick_place_like, 1, max_solutions=3)
    parallel = _plan(_pick_place_like, 2, max_solutions=3)
    assert _describe(parallel) == _describe(serial)


def test_a_killed_worker_loses_nothing() -> None:
    serial = _plan(_pick_place_like, 1)
    task = _pick_place_like()
    with ProcessExecutor(task, None, 2) as executor:
        os.kill(executor.worker_pids[0], signal.SIGKILL)
        task.plan()
    assert _describe(task) == _describe(serial)


def _outstanding_after_prefetching(
    executor: ProcessExecutor, seconds: float, more_than: int
) -> int:
    """``jobs_outstanding`` once it exceeds ``more_than``, or after ``seconds`` of prefetching."""
    deadline = time.monotonic() + seconds
    while executor.jobs_outstanding <= more_than and time.monotonic() < deadline:
        executor.prefetch()  # collects the replies there are, then hands out jobs to free workers
        time.sleep(0.01)
    return executor.jobs_outstanding


class Burst(Numbers):
    """Spawns all of ``0..n-1`` in its one compute."""

    def compute(self) -> None:
        while self.i < self.n:
            super().compute()


def test_nothing_is_guessed_once_the_run_has_its_solutions() -> None:
    fw = Direction.FORWARD
    task = Task("t", [Burst("start", 30), PureStep("a", 1, fw), PureStep("b", 2, fw)])
    with ProcessExecutor(task, None, 2) as executor:
        task.plan(max_solutions=1)
        found = task.num_solutions  # the last step may have found more than one
        left = executor.jobs_outstanding  # kept for a resumed run
        executor.begin(None, found)  # a run that wants no more solutions than there are
        assert _outstanding_after_prefetching(executor, 0.5, left) == left
        executor.begin(None, found + 1)  # one solution short: guessing goes on
        assert _outstanding_after_prefetching(executor, 30, left) > left
        executor.end()


def test_close_ends_the_workers_and_detaches() -> None:
    task = _pick_place_like()
    executor = ProcessExecutor(task, None, 2)
    executor.start()
    pids = executor.worker_pids
    assert len(pids) == 3  # two computing ahead, one for the jobs the scheduler waits for
    assert task.executor is executor
    task.plan(max_solutions=1)
    executor.close()
    assert task.executor is None
    for pid in pids:
        with pytest.raises(ProcessLookupError):
            os.kill(pid, 0)


def test_the_workers_computing_ahead_yield_the_cpu_to_the_one_the_scheduler_waits_on() -> None:
    from taskc.parallel.executor import AHEAD_NICENESS

    mine = os.getpriority(os.PRIO_PROCESS, 0)
    with ProcessExecutor(_pick_place_like(), None, 2) as executor:
        awaited, *ahead = executor.worker_pids
        assert os.getpriority(os.PRIO_PROCESS, awaited) == mine
        expected = min(mine + AHEAD_NICENESS, 19)
        deadline = time.monotonic() + 30  # a worker lowers its priority as it starts
        while time.monotonic() < deadline:
            if all(os.getpriority(os.PRIO_PROCESS, pid) == expected for pid in ahead):
                break
            time.sleep(0.01)
        assert [os.getpriority(os.PRIO_PROCESS, pid) for pid in ahead] == [expected, expected]


def test_jobs_must_be_positive() -> None:
    with pytest.raises(ValueError, match="jobs must be at least 1, not 0"):
        ProcessExecutor(_pick_place_like(), None, 0)


def _numeric_threads_after_limit(queue: Any) -> None:
    from threadpoolctl import threadpool_info

    from taskc.parallel.worker import one_thread_numerics

    one_thread_numerics()
    queue.put([info["num_threads"] for info in threadpool_info()])


def test_a_worker_limits_blas_and_openmp_to_one_thread_and_the_scheduler_keeps_its_own() -> None:
    import multiprocessing

    import numpy  # noqa: F401  (its BLAS is one of the libraries)
    from threadpoolctl import threadpool_info

    from taskc.parallel.worker import numerics

    before = [info["num_threads"] for info in threadpool_info()]
    if max(before, default=1) == 1:
        pytest.skip("the numeric libraries run on one thread here anyway (one core)")
    numerics()  # what the executor does before it forks
    context = multiprocessing.get_context("fork")
    queue = context.Queue()
    child = context.Process(target=_numeric_threads_after_limit, args=(queue,))
    child.start()
    threads = queue.get(timeout=60)
    child.join(timeout=60)
    assert threads and set(threads) == {1}
    assert [info["num_threads"] for info in threadpool_info()] == before


def _kept_after_a_plan(
    recompile: Callable[[int], tuple[Task, None]], *, finish: bool
) -> ProcessExecutor:
    """An executor with workers kept from a plan of ``_pick_place_like`` (close it)."""
    first = _pick_place_like()
    executor = ProcessExecutor(first, None, 2, recompile=recompile)
    executor.start()
    first.plan(max_solutions=2)
    executor.detach(finish=finish)
    assert first.executor is None
    return executor


def test_kept_workers_plan_a_fresh_tree_as_new_ones_would() -> None:
    serial = _plan(_pick_place_like, 1)
    executor = _kept_after_a_plan(lambda seed: (_pick_place_like(), None), finish=True)
    try:
        awaited = executor.worker_pids[0]
        remote = executor.jobs_remote
        second = _pick_place_like()
        executor.prepare(second.seed)
        executor.attach(second, None)
        assert second.executor is executor
        assert executor.worker_pids[0] == awaited
        assert len(executor.worker_pids) == 3
        second.plan()
        assert executor.jobs_remote > remote
    finally:
        executor.close()
    assert _describe(second) == _describe(serial)


def test_a_worker_whose_own_tree_differs_is_retired_and_the_search_is_unchanged() -> None:
    serial = _plan(_pick_place_like, 1)
    executor = _kept_after_a_plan(lambda seed: (_with_alternatives(), None), finish=False)
    try:
        kept = executor.worker_pids
        second = _pick_place_like()
        executor.prepare(second.seed)
        executor.attach(second, None)
        second.plan()
    finally:
        executor.close()
    assert kept and not any(alive(pid) for pid in kept)
    assert _describe(second) == _describe(serial)


def test_prepare_needs_a_recompile_function() -> None:
    executor = ProcessExecutor(_pick_place_like(), None, 2)
    with pytest.raises(ValueError, match="prepare needs the recompile function"):
        executor.prepare(0)
