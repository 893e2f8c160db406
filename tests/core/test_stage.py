"""Stage basics: solution callbacks, cost-ordered storage, failures kept and counted."""

from __future__ import annotations

from taskc.core import Solution, SubTrajectory, Task
from taskc.testing import INF, GeneratorMockup


def test_solution_callbacks_fire_once_per_solution_until_removed() -> None:
    gen = GeneratorMockup([1, 2, 3])
    seen: list[float] = []
    callback = gen.add_solution_callback(lambda s: seen.append(s.cost))
    t = Task(stages=[gen])
    t.init()
    gen.run_compute()
    assert seen == [1]
    gen.remove_solution_callback(callback)
    gen.run_compute()
    assert seen == [1]


def test_equal_costs_are_stored_behind_existing_ones() -> None:
    gen = GeneratorMockup([2, 1, 2, 1, 0])
    created: list[Solution] = []
    gen.add_solution_callback(created.append)
    t = Task(stages=[gen])
    assert t.plan()
    a, b, c, d, e = created
    assert gen.solutions == [e, b, d, a, c]


def test_failures_are_kept_and_counted() -> None:
    gen = GeneratorMockup([INF, 1, INF])
    t = Task(stages=[gen])
    assert t.plan()
    assert gen.num_failures == 2
    assert [f.comment for f in gen.failures] == ["scripted failure"] * 2
    assert all(f.is_failure for f in gen.failures)
    gen.silent_failure()
    assert gen.num_failures == 3 and len(gen.failures) == 2


def test_mark_as_failure_prepends_the_reason() -> None:
    s = SubTrajectory(cost=3.0, comment="tried")
    s.mark_as_failure("collision")
    assert s.is_failure
    assert s.comment == "collision, tried"
    s.add_comment("cost note")
    assert s.comment == "collision, tried (cost note)"


def test_equal_cost_solutions_keep_their_order_of_arrival() -> None:
    gen = GeneratorMockup([2, 1, 3, 1, 2, 1])
    arrived: list[Solution] = []
    gen.add_solution_callback(arrived.append)
    assert Task(stages=[gen]).plan()
    assert [s.cost for s in gen.solutions] == [1, 1, 1, 2, 2, 3]
    expected = sorted(arrived, key=lambda s: s.cost)  # a stable sort
    assert [id(s) for s in gen.solutions] == [id(s) for s in expected]
