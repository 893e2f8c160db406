"""Scheduling details: compatibility, per-container pruning, quirks fixed."""

from __future__ import annotations

from typing import Any

from taskc.core import Alternatives, Generator, InterfaceState, SerialContainer, Task
from taskc.testing import INF, BackwardMockup, ConnectMockup, ForwardMockup, GeneratorMockup


class Scene:
    """A scene that is compatible only with scenes of the same colour."""

    def __init__(self, colour: str) -> None:
        self.colour = colour

    def is_compatible(self, other: Any) -> bool:
        return isinstance(other, Scene) and other.colour == self.colour


def test_connect_skips_incompatible_pairs_via_scene_method() -> None:
    con = ConnectMockup()
    t = Task(
        stages=[
            Alternatives(
                "left",
                [
                    GeneratorMockup([1], scene=Scene("red")),
                    GeneratorMockup([2], scene=Scene("blue")),
                ],
            ),
            con,
            GeneratorMockup([10], scene=Scene("red")),
        ]
    )
    assert t.plan()
    assert [s.cost for s in t.solutions] == [11]
    assert con.runs == 1


def test_connect_compares_plain_scenes_with_equality() -> None:
    t = Task(
        stages=[
            GeneratorMockup([1, 2], scene="a"),
            ConnectMockup(),
            GeneratorMockup([10], scene="a"),
        ]
    )
    assert t.plan()
    assert t.num_solutions == 2
    t = Task(
        stages=[GeneratorMockup([1], scene="a"), ConnectMockup(), GeneratorMockup([10], scene="b")]
    )
    assert not t.plan()


def test_pruning_can_be_enabled_per_container() -> None:
    bwd = BackwardMockup()
    inner = SerialContainer("s", [bwd, GeneratorMockup([0]), ForwardMockup([INF])], pruning=True)
    t = Task(stages=[inner])
    assert not t.pruning
    assert not t.plan()
    assert bwd.runs == 0


def test_pruning_is_off_by_default() -> None:
    assert not Task().pruning
    assert not SerialContainer("s").properties.get("pruning")


class UnguardedOneShot(Generator):
    """Spawns whenever computed, however often: relies on the scheduler asking first."""

    def __init__(self) -> None:
        super().__init__("one shot")
        self.runs = 0

    def can_compute(self) -> bool:
        return self.runs == 0

    def compute(self) -> None:
        self.runs += 1
        self.spawn(InterfaceState(), 1.0)


def test_alternatives_asks_can_compute_before_computing_quirk_fixed() -> None:
    """MTC's Alternatives computes every child each round (mtc.md §2.4, quirk)."""
    once = UnguardedOneShot()
    t = Task(stages=[Alternatives("alt", [once, GeneratorMockup([2, 3, 4])])])
    assert t.plan()
    assert once.runs == 1
    assert [s.cost for s in t.solutions] == [1, 2, 3, 4]


def test_deeper_partial_solutions_are_extended_first() -> None:
    """Depth-first: a state two stages deep is processed before a fresh one."""
    order: list[float] = []

    class Recording(ForwardMockup):
        def compute_forward(self, start: InterfaceState) -> None:
            order.append(start.priority.cost)
            super().compute_forward(start)

    t = Task(stages=[GeneratorMockup([5, 1], 2), ForwardMockup(0.0), Recording(0.0)])
    assert t.plan()
    assert order == [1.0, 5.0]
