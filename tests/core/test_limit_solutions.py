"""LimitSolutions (mtc.md §9.6)."""

from __future__ import annotations

import pytest

from taskc.core import LimitSolutions, Task
from taskc.errors import InitError
from taskc.testing import DelayingWrapper, GeneratorMockup

from ._helpers import costs


def test_returns_max_solutions() -> None:
    t = Task(stages=[LimitSolutions("limit", GeneratorMockup([2, 1, 3]), max_solutions=2)])
    assert t.plan()
    assert t.num_solutions == 2


def test_returns_all_child_solutions_if_fewer_than_max() -> None:
    t = Task(stages=[LimitSolutions("limit", GeneratorMockup([2, 1, 3]), max_solutions=5)])
    assert t.plan()
    assert t.num_solutions == 3


def test_returns_best_buffered_solutions() -> None:
    t = Task(stages=[LimitSolutions("limit", GeneratorMockup([4, 2, 3, 1], 4), max_solutions=3)])
    assert t.plan()
    assert costs(t) == [2, 3, 4]  # cost 1 came fourth, when the buffer was full


def test_child_not_called_after_limit_reached() -> None:
    gen = GeneratorMockup([4, 2, 3, 1])
    t = Task(
        stages=[DelayingWrapper([0, 0, 1, 1, 1], LimitSolutions("limit", gen, max_solutions=1))]
    )
    assert t.plan()
    assert t.num_solutions == 1
    assert gen.runs == 1


def test_max_solutions_is_required() -> None:
    t = Task(stages=[LimitSolutions("limit", GeneratorMockup())])
    with pytest.raises(InitError, match="task/limit: property 'max_solutions'"):
        t.init()
