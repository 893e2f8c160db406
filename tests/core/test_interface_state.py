"""Interface-state priorities, the sorted Interface and state pairs (mtc.md §0.3, §9.6)."""

from __future__ import annotations

from taskc.core import Interface, InterfaceState, Priority, StatePair, Status, Update


def P(depth: int, cost: float, status: Status = Status.ENABLED) -> Priority:
    return Priority(status, depth, cost)


def test_priority_compare() -> None:
    assert P(1, 0) < P(0, 0)
    assert P(1, 42) < P(0, 0)
    assert P(0, 0) < P(0, 42)
    for disabled in (Status.ARMED, Status.PRUNED):
        assert P(0, 1e9) < P(100, 0, disabled)
        assert not P(100, 0, disabled) < P(0, 1e9)
    assert P(5, 0, Status.ARMED) < P(5, 0, Status.PRUNED)


def state(depth: int, cost: float = 0.0) -> InterfaceState:
    s = InterfaceState()
    s.priority = P(depth, cost)
    return s


def depths(interface: Interface) -> list[int]:
    return [s.priority.depth for s in interface]


def test_interface_update() -> None:
    events: list[Update] = []
    i = Interface(notify=lambda s, u: events.append(u))
    a, b = state(1), state(3)
    i.add(a)
    i.add(b)
    assert depths(i) == [3, 1]
    i.update_priority(a, P(5, 0))
    assert depths(i) == [5, 3]
    i.update_priority(a, P(6, 0, Status.ARMED))
    assert depths(i) == [3, 6]
    assert i.states[-1].status is Status.ARMED
    assert events[:2] == [Update.NEW, Update.NEW]
    assert events[2] == Update.PRIORITY
    assert events[3] == Update.STATUS | Update.PRIORITY


def test_interface_insertion_is_stable() -> None:
    i = Interface()
    states = [state(1, 0.0) for _ in range(5)]
    for s in states:
        i.add(s)
    assert i.states == states
    i.update_priority(states[0], P(1, 0.0))  # unchanged priority: no move
    assert i.states == states


def pair(a: Priority, b: Priority) -> tuple[int, int, float]:
    s, t = InterfaceState(), InterfaceState()
    s.priority, t.priority = a, b
    return StatePair(s, t, 0).key()[:3]


def test_state_pairs_compare() -> None:
    assert pair(P(1, 0), P(0, 1)) < pair(P(1, 1), P(0, 1))
    assert pair(P(1, 1), P(1, 1)) < pair(P(1, 0), P(0, 0))
    enabled = pair(P(0, 10), P(0, 10))
    for disabled in (Status.ARMED, Status.PRUNED):
        assert enabled < pair(P(5, 0, disabled), P(5, 0))
        assert enabled < pair(P(5, 0), P(5, 0, disabled))
