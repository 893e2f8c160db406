"""Connect-Connect enumeration (mtc.md §9.2), with the connect mockup."""

from __future__ import annotations

from taskc.core import Task
from taskc.testing import INF, ConnectMockup, ForwardMockup, GeneratorMockup, PredefinedCosts

from ._helpers import costs


def test_connect_connect_succ_succ_enumerates_every_combination() -> None:
    t = Task(
        stages=[
            GeneratorMockup([1, 2, 3]),
            ConnectMockup(),
            GeneratorMockup([10, 20]),
            ConnectMockup(),
            GeneratorMockup([0]),
        ]
    )
    assert t.plan()
    assert costs(t) == [11, 12, 13, 21, 22, 23]


def test_connect_connect_fail_succ() -> None:
    t = Task(
        stages=[
            GeneratorMockup(),
            ConnectMockup(PredefinedCosts.constant(INF)),
            GeneratorMockup(),
            ConnectMockup(),
            GeneratorMockup(),
            ForwardMockup(PredefinedCosts.constant(0.0), 0),
        ]
    )
    assert not t.plan()


def test_unique_enumeration_attempts_each_pair_once() -> None:
    con1 = ConnectMockup()
    con2 = ConnectMockup(PredefinedCosts([INF, 0, 0, 0], finite=False))
    t = Task(
        stages=[
            GeneratorMockup([1, 2, 3]),
            con1,
            GeneratorMockup([10, 20]),
            con2,
            GeneratorMockup([100, 200]),
        ]
    )
    assert t.plan()
    assert costs(t) == [121, 122, 123, 211, 212, 213, 221, 222, 223]
    assert con1.runs == 6
    assert con2.runs == 4
