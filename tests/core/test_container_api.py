"""Container children API: insertion order, indices, lookup by path (mtc.md §2.1, §9.1)."""

from __future__ import annotations

import pytest

from taskc.core import SerialContainer, Task, Wrapper
from taskc.errors import InitError
from taskc.testing import ForwardMockup, GeneratorMockup


def test_insertion_order_and_parents() -> None:
    s = SerialContainer("s")
    g, f, f2, g2 = GeneratorMockup(), ForwardMockup(), ForwardMockup(), GeneratorMockup()
    s.insert(g)
    assert s.children == [g]
    s.insert(f)
    assert s.children == [g, f]
    s.insert(f2, 1)
    assert s.children == [g, f2, f]
    s.insert(g2)
    assert s.children == [g, f2, f, g2]
    assert all(c.parent is s for c in s.children)
    n = len(s)
    for pos in range(n):
        assert s[pos] is s[pos - n]


@pytest.mark.parametrize(("before", "index"), [(0, 0), (-1, 2), (-2, 1), (-3, 0), (-4, 2), (99, 2)])
def test_insert_positions(before: int, index: int) -> None:
    s = SerialContainer("s", [GeneratorMockup(), GeneratorMockup()])
    x = GeneratorMockup()
    s.insert(x, before)
    assert s.children.index(x) == index


def test_stage_has_one_parent() -> None:
    g = GeneratorMockup()
    SerialContainer("a", [g])
    with pytest.raises(ValueError, match="already belongs to 'a'"):
        SerialContainer("b", [g])


def test_init_of_empty_container_fails() -> None:
    with pytest.raises(InitError, match="task: no children"):
        Task().init()


def test_find_child() -> None:
    a, b, c = GeneratorMockup(name="a"), GeneratorMockup(name="b"), GeneratorMockup(name="c")
    d = GeneratorMockup(name="d")
    container_c = SerialContainer("c", [d])
    s = SerialContainer("s", [a, b, c, container_c])
    assert s.find_child("c") is c
    assert s.find_child("d") is None
    assert s.find_child("c/d") is d
    t = Task(stages=[SerialContainer("inner", [GeneratorMockup(name="x")])])
    assert t.find_child("inner/x") is t["inner/x"]
    with pytest.raises(KeyError):
        t["nope"]


def test_wrapper_holds_a_single_child() -> None:
    w = Wrapper("w", GeneratorMockup())
    with pytest.raises(ValueError, match="single child"):
        w.insert(GeneratorMockup())
