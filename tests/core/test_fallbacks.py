"""Fallbacks in its three modes (mtc.md §9.3)."""

from __future__ import annotations

from taskc.core import (
    Fallbacks,
    InterfaceState,
    PropagatingEitherWay,
    SerialContainer,
    Solution,
    Stage,
    Task,
    WrappedSolution,
    Wrapper,
)
from taskc.testing import (
    INF,
    BackwardMockup,
    ConnectMockup,
    ForwardMockup,
    GeneratorMockup,
    PredefinedCosts,
)

from ._helpers import costs

const = PredefinedCosts.constant
single = PredefinedCosts.single


def test_generator_mode_stays_with_first_successful() -> None:
    t = Task(
        stages=[
            Fallbacks(
                "fb",
                [
                    GeneratorMockup(single(INF)),
                    GeneratorMockup(single(1)),
                    GeneratorMockup(single(2)),
                ],
            )
        ]
    )
    assert t.plan()
    assert costs(t) == [1.0]


def _propagate(*children: object, gen: GeneratorMockup | None = None) -> Task:
    fb = Fallbacks("fb", list(children))  # type: ignore[arg-type]
    return Task(stages=[gen or GeneratorMockup(single(0)), fb])


def test_failing_no_solutions() -> None:
    t = _propagate(ForwardMockup([], 0), ForwardMockup([], 0))
    assert not t.plan()
    assert t.num_solutions == 0


def test_failing_with_failed_solutions() -> None:
    t = _propagate(ForwardMockup(const(INF)), ForwardMockup(const(INF)))
    assert not t.plan()
    assert t.num_solutions == 0


def test_compute_first_successful_stage_only() -> None:
    second = ForwardMockup(const(0))
    t = _propagate(ForwardMockup(const(0)), second)
    assert t.plan()
    assert t.num_solutions == 1
    assert second.runs == 0


def test_compute_first_successful_stage_per_solution_only() -> None:
    t = Task(
        stages=[
            GeneratorMockup([2, 1]),
            ForwardMockup([2, 0, 2, 0], 2),
            Fallbacks(
                "fb",
                [ForwardMockup([INF, INF, 110, 120]), ForwardMockup([210, 220, 0, 0])],
            ),
        ]
    )
    assert t.plan()
    assert costs(t) == [113, 124, 212, 221]


def test_successful_with_mixed_solutions() -> None:
    second = ForwardMockup(single(2))
    t = _propagate(ForwardMockup([INF, 1.0], 2), second)
    assert t.plan()
    assert costs(t) == [1.0]
    assert second.runs == 0


def test_successful_with_mixed_solutions_2() -> None:
    t = _propagate(ForwardMockup([1.0, INF], 2), ForwardMockup(single(2)))
    assert t.plan()
    assert costs(t) == [1.0]


def test_active_child_reset_for_each_job() -> None:
    fwd1, fwd2 = ForwardMockup(const(10)), ForwardMockup(const(20))
    t = _propagate(fwd1, fwd2, gen=GeneratorMockup([1, INF, 3]))
    assert t.plan()
    assert costs(t) == [11, 13]
    assert [s.cost for s in fwd1.solutions] == [10, 10]
    assert fwd2.solutions == []


def test_connect_stage_inside_fallbacks() -> None:
    t = Task(
        stages=[
            GeneratorMockup([1, 2]),
            Fallbacks("fb", [ConnectMockup([0, 0, INF, 0]), ConnectMockup(const(100))]),
            GeneratorMockup([10, 20]),
        ]
    )
    assert t.plan()
    assert costs(t) == [11, 12, 22, 121]


def test_connect_inside_serial_inside_fallbacks() -> None:
    inner = SerialContainer(
        "inner",
        [
            ForwardMockup(const(0)),
            ConnectMockup(const(1)),
            BackwardMockup(const(INF)),
            GeneratorMockup(single(2)),
        ],
    )
    t = _propagate(inner, ForwardMockup(const(4)), gen=GeneratorMockup([0]))
    assert t.plan()
    assert costs(t) == [4.0]


def test_connect_mode_rejects_non_connecting_children() -> None:
    import pytest

    from taskc.errors import InitError

    t = Task(
        stages=[
            GeneratorMockup(),
            Fallbacks("fb", [ConnectMockup(), SerialContainer("s", [ConnectMockup()])]),
            GeneratorMockup(),
        ]
    )
    with pytest.raises(InitError, match="task/fb/s: a connecting Fallbacks container"):
        t.init()


class PredicateFilter(Wrapper):
    """Test-local stand-in for the stages layer's predicate filter."""

    def __init__(self, stage: Stage, accept: bool) -> None:
        super().__init__("filter", stage)
        self.accept = accept

    def on_child_solution(self, child: Stage, solution: Solution) -> None:
        cost = solution.cost if self.accept else INF
        lifted = WrappedSolution(solution, cost, "rejected" if not self.accept else None)
        self.lift_solution(lifted, solution.start, solution.end)


class NoOp(PropagatingEitherWay):
    """Test-local stand-in: passes the state on unchanged."""

    def __init__(self) -> None:
        super().__init__("noop")

    def compute_forward(self, start: InterfaceState) -> None:
        self.send_forward(start, start.copy(), 0.0)


def test_filter_propagates_failures() -> None:
    t = _propagate(
        PredicateFilter(ForwardMockup(const(INF)), accept=False),
        PredicateFilter(ForwardMockup(const(2.0)), accept=True),
        NoOp(),
    )
    assert t.plan()
    assert costs(t) == [2.0]
