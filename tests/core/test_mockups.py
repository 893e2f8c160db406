"""The mockups themselves (mtc.md §9.0, §9.6 test_mockups.cpp)."""

from __future__ import annotations

import pytest

from taskc.core import Task
from taskc.testing import (
    INF,
    ConnectMockup,
    DelayingWrapper,
    ForwardMockup,
    GeneratorMockup,
    PredefinedCosts,
    reset_mockup_ids,
)


def test_predefined_costs() -> None:
    finite = PredefinedCosts([1, 2])
    assert [finite.cost(), finite.cost()] == [1, 2]
    assert finite.exhausted()
    with pytest.raises(IndexError):
        finite.cost()
    constant = PredefinedCosts([1, 2], finite=False)
    assert [constant.cost() for _ in range(4)] == [1, 2, 2, 2]
    assert not constant.exhausted()
    assert PredefinedCosts.single(3).cost() == 3
    assert PredefinedCosts.constant(INF).cost() == INF


def test_generator_mockup_computes_its_costs_then_stops() -> None:
    gen = GeneratorMockup([1, 2, 3])
    t = Task(stages=[gen])
    t.init()
    for _ in range(3):
        assert gen.can_compute()
        gen.run_compute()
    assert not gen.can_compute()
    assert [s.cost for s in gen.solutions] == [1, 2, 3]


def test_delaying_wrapper() -> None:
    gen = GeneratorMockup([1, 2, 3])
    wrapper = DelayingWrapper([1, 0, 2], gen)
    t = Task(stages=[wrapper])
    t.init()
    seen, runs = [], []
    while wrapper.can_compute():
        wrapper.run_compute()
        seen.append([s.cost for s in gen.solutions])
        runs.append(gen.runs)
    assert seen == [[], [1], [1, 2], [1, 2], [1, 2], [1, 2, 3]]
    assert runs == [0, 1, 2, 2, 2, 3]


def test_auto_names_and_reset() -> None:
    assert [GeneratorMockup().name, GeneratorMockup().name, ConnectMockup().name] == [
        "GEN1",
        "GEN2",
        "CON1",
    ]
    reset_mockup_ids()
    assert ForwardMockup().name == "FWD1"


def test_forward_mockup_with_zero_solutions_is_silent() -> None:
    fwd = ForwardMockup(PredefinedCosts.constant(0.0), 0)
    t = Task(stages=[GeneratorMockup(), fwd])
    assert not t.plan()
    assert fwd.runs == 1
    assert fwd.num_failures == 0
