"""The task: planning loop, timeout, preemption, reuse, seeds and reports (mtc.md §6, §9.1)."""

from __future__ import annotations

import threading
import time

import numpy as np

from taskc.core import InterfaceState, PlanStatus, SerialContainer, Task
from taskc.testing import (
    INF,
    ConnectMockup,
    ForwardMockup,
    GeneratorMockup,
    MonitoringGeneratorMockup,
    PredefinedCosts,
    TimedForwardMockup,
)

from ._helpers import costs


def test_plan_max_solutions_and_resume() -> None:
    t = Task(stages=[GeneratorMockup(PredefinedCosts.constant(0)), ForwardMockup()])
    assert t.plan(3) is PlanStatus.SUCCESS
    assert t.num_solutions == 3
    assert t.plan(5)  # resumes, no reset
    assert t.num_solutions == 5
    t.reset()
    assert t.plan(1)
    assert t.num_solutions == 1


def test_plan_failed_without_solutions() -> None:
    t = Task(stages=[GeneratorMockup([INF])])
    status = t.plan()
    assert status is PlanStatus.FAILED
    assert not status


def timed_task() -> tuple[Task, TimedForwardMockup]:
    fwd = TimedForwardMockup(0.01)
    return Task(stages=[GeneratorMockup(PredefinedCosts.constant(0)), fwd]), fwd


def test_timeout_budgets() -> None:
    t, _ = timed_task()
    assert t.plan(3)
    assert t.num_solutions == 3
    t.reset()
    assert t.plan(timeout=0.0) is PlanStatus.TIMED_OUT
    assert t.num_solutions == 0
    t.reset()
    assert t.plan(timeout=0.01)
    assert t.num_solutions == 1
    # 0.02 s: two 10 ms iterations fit unless the machine stalls this thread for
    # 10 ms or more; allow a few attempts before calling it a failure.
    counts = []
    for _ in range(3):
        t.reset()
        assert t.plan(timeout=0.02)
        counts.append(t.num_solutions)
        if counts[-1] == 2:
            break
    assert counts[-1] == 2, counts
    assert max(counts) == 2


def test_cut_short_tells_a_timeout_from_the_end_of_the_search() -> None:
    t, _ = timed_task()
    assert t.plan(3) is PlanStatus.SUCCESS
    assert not t.cut_short  # stopped at max_solutions
    t.reset()
    assert t.plan(timeout=0.01) is PlanStatus.SUCCESS  # a solution before the cut...
    assert t.cut_short  # ...but stopped by the timeout
    done = Task(stages=[GeneratorMockup([0.0, 1.0]), ForwardMockup()])
    assert done.plan() is PlanStatus.SUCCESS
    assert not done.cut_short  # exhaustive, ran to the end


def preempt_task() -> tuple[Task, GeneratorMockup, TimedForwardMockup, TimedForwardMockup]:
    gen = GeneratorMockup(PredefinedCosts.constant(0))
    f1, f2 = TimedForwardMockup(0.01), TimedForwardMockup(0.01)
    return Task(stages=[gen, f1, f2]), gen, f1, f2


def test_preempt_before_plan() -> None:
    t, gen, f1, f2 = preempt_task()
    t.preempt()
    result: list[PlanStatus] = []

    def later() -> None:
        time.sleep(0.01)
        result.append(t.plan(1))

    thread = threading.Thread(target=later)
    thread.start()
    thread.join()
    assert result == [PlanStatus.PREEMPTED]
    assert t.num_solutions == 0
    assert (gen.runs, f1.runs, f2.runs) == (0, 0, 0)
    assert t.plan(1)  # the request was consumed


class SignallingForward(TimedForwardMockup):
    """Sets ``started`` when its (10 ms) compute begins."""

    def __init__(self) -> None:
        super().__init__(0.01)
        self.started = threading.Event()

    def compute_forward(self, start: InterfaceState) -> None:
        self.started.set()
        super().compute_forward(start)


def test_preempt_from_another_thread_during_plan() -> None:
    """MTC preempts 5 ms into planning; here, once the first 10 ms stage is running."""
    gen = GeneratorMockup(PredefinedCosts.constant(0))
    f1, f2 = SignallingForward(), TimedForwardMockup(0.01)
    t = Task(stages=[gen, f1, f2])
    t.init()
    result: list[PlanStatus] = []
    thread = threading.Thread(target=lambda: result.append(t.plan(1)))
    thread.start()
    assert f1.started.wait(5.0)
    t.preempt()
    thread.join()
    assert result == [PlanStatus.PREEMPTED]
    assert t.num_solutions == 0
    assert (gen.runs, f1.runs, f2.runs) == (1, 1, 0)
    assert t.plan(1)


def test_reuse_with_monitoring_generator() -> None:
    gen = GeneratorMockup(name="fixed")
    t = Task(stages=[gen, ConnectMockup(), MonitoringGeneratorMockup("fixed")])
    assert t.plan(1)
    t.reset()
    gen.costs = PredefinedCosts([0.0])
    assert t.plan(1)


def test_monitoring_generator_needs_a_stage() -> None:
    import pytest

    from taskc.errors import InitError

    t = Task(stages=[GeneratorMockup(), ConnectMockup(), MonitoringGeneratorMockup()])
    with pytest.raises(InitError, match="task/MON1: no monitored stage defined"):
        t.init()
    t = Task(stages=[GeneratorMockup(), ConnectMockup(), MonitoringGeneratorMockup("nope")])
    with pytest.raises(InitError, match="monitored stage 'nope' not found"):
        t.init()


def test_solutions_are_sorted_and_stable() -> None:
    t = Task(stages=[GeneratorMockup([3, 1, 2, 1])])
    assert t.plan()
    assert costs(t) == [1, 1, 2, 3]
    first, second = t.solutions[:2]
    assert first.start is not None and second.start is not None
    # equal costs keep their order of arrival
    assert t.root.children[0].solutions[0] is first.children()[0]


def test_rng_is_derived_from_seed_and_path() -> None:
    a, b = Task(seed=7), Task(seed=7)
    assert np.array_equal(a.rng("x/y").random(3), b.rng("x/y").random(3))
    assert not np.array_equal(Task(seed=7).rng("x/y").random(3), Task(seed=8).rng("x/y").random(3))
    assert not np.array_equal(Task(seed=7).rng("x/y").random(3), Task(seed=7).rng("x/z").random(3))
    t = Task(seed=1)
    first = t.rng("p").random()
    assert t.rng("p").random() != first  # a continuing stream
    t.reset()
    assert t.rng("p").random() == first


def test_stage_rng_uses_the_task() -> None:
    gen = GeneratorMockup()
    t = Task(stages=[SerialContainer("s", [gen])], seed=3)
    t.init()
    assert gen.path == "task/s/GEN1"
    assert gen.rng is t.rng("task/s/GEN1")


def test_print_state_and_statistics() -> None:
    fwd = ForwardMockup([INF, 1.0])
    t = Task(stages=[GeneratorMockup([0, 0]), fwd])
    t.plan()
    text = t.print_state()
    lines = text.splitlines()
    assert lines[0].startswith("task")
    assert "← →" in lines[0] and "1 solution " in lines[0]
    assert lines[2].startswith("  FWD1") and "→ →" in lines[2] and "1 failure " in lines[2]
    stats = {s.path: s for s in t.statistics()}
    assert set(stats) == {"", "GEN1", "FWD1"}
    assert stats["FWD1"].num_failures == 1
    assert stats["FWD1"].num_solutions == 1
    assert stats["FWD1"].full_path == "task/FWD1"
    assert stats[""].time_s >= stats["FWD1"].time_s >= 0.0
    assert stats["FWD1"].to_dict()["flow"] == "→ →"


def test_explain_failure_names_first_failing_stage() -> None:
    t = Task(stages=[GeneratorMockup(), SerialContainer("s", [ForwardMockup([INF])])])
    assert not t.plan()
    assert t.explain_failure() == "Failing stage:\ntask/s/FWD1 (0/1): scripted failure"
    t = Task(stages=[GeneratorMockup([1])])
    assert t.plan()
    assert t.explain_failure() == ""


def test_task_callbacks_run_every_iteration() -> None:
    t = Task(stages=[GeneratorMockup([1, 2, 3])])
    calls: list[int] = []
    t.add_task_callback(lambda task: calls.append(task.num_solutions))
    t.plan()
    assert calls == [1, 2, 3]
