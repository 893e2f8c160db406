"""ParallelTest interface tables of MTC's test_container.cpp (mtc.md §9.1), on Alternatives."""

from __future__ import annotations

import itertools

import pytest

from taskc.core import (
    CONNECT,
    GENERATE,
    PROPAGATE_BACKWARDS,
    PROPAGATE_FORWARDS,
    Alternatives,
)

from ._helpers import MAKERS, resolve

ALL = list(itertools.product([False, True], repeat=2))

CASES = [
    ((True, True), ["GEN", "GEN"], GENERATE),
    ((False, False), ["CONN", "CONN"], CONNECT),
    ((False, False), ["GEN", "GEN"], None),
    ((True, False), ["GEN", "GEN"], None),
    ((False, True), ["GEN", "GEN"], None),
    ((True, False), ["CONN", "CONN"], None),
    ((False, True), ["CONN", "CONN"], None),
    ((True, True), ["CONN", "CONN"], None),
    # init_propagating
    ((False, True), ["FW", "FW"], PROPAGATE_FORWARDS),
    ((False, False), ["FW", "FW"], None),
    ((True, False), ["FW", "FW"], None),
    ((True, True), ["FW", "FW"], None),
    ((True, False), ["BW", "BW"], PROPAGATE_BACKWARDS),
    ((False, False), ["BW", "BW"], None),
    ((False, True), ["BW", "BW"], None),
    ((True, True), ["BW", "BW"], None),
    # init_any
    ((True, True), ["ANY", "ANY"], None),
    ((False, False), ["ANY", "ANY"], None),
    ((False, True), ["ANY", "ANY"], PROPAGATE_FORWARDS),
    ((True, False), ["ANY", "ANY"], PROPAGATE_BACKWARDS),
    ((True, False), ["BW", "ANY"], PROPAGATE_BACKWARDS),
    ((False, True), ["ANY", "FW"], PROPAGATE_FORWARDS),
    ((False, True), ["FW", "ANY", "FW"], PROPAGATE_FORWARDS),
]


@pytest.mark.parametrize(("ends", "children", "flags"), CASES)
def test_parallel_interface_table(
    ends: tuple[bool, bool], children: list[str], flags: object
) -> None:
    container = Alternatives("alt", [MAKERS[c]() for c in children])
    errors = resolve(container, *ends)
    if flags is None:
        assert errors
    else:
        assert errors == []
        assert container.required_interface() == flags
        assert all(c.required_interface() == flags for c in container.children)


MISMATCHING = [
    ("BW", "CONN"),
    ("FW", "CONN"),
    ("ANY", "CONN"),
    ("BW", "GEN"),
    ("FW", "GEN"),
    ("ANY", "GEN"),
    ("CONN", "GEN"),
    ("BW", "FW"),
]


@pytest.mark.parametrize("ends", ALL)
@pytest.mark.parametrize("pair", MISMATCHING)
def test_parallel_init_mismatching(ends: tuple[bool, bool], pair: tuple[str, str]) -> None:
    container = Alternatives("alt", [MAKERS[c]() for c in pair])
    assert resolve(container, *ends)
