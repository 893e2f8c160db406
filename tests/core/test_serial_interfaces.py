"""SerialTest interface tables of MTC's test_container.cpp (mtc.md §9.1)."""

from __future__ import annotations

import pytest

from taskc.core import (
    CONNECT,
    GENERATE,
    PROPAGATE_BACKWARDS,
    PROPAGATE_FORWARDS,
    Alternatives,
    Fallbacks,
    SerialContainer,
    Stage,
)

from ._helpers import MAKERS, resolve

S, F = True, False


Spec = str | tuple[str, list["Spec"]]


def build(spec: Spec) -> Stage:
    """'GEN' etc., or ('serial'|'alt'|'fb', [children])."""
    if isinstance(spec, str):
        return MAKERS[spec]()
    kind, children = spec
    cls = {"serial": SerialContainer, "alt": Alternatives, "fb": Fallbacks}[kind]
    return cls(kind, [build(c) for c in children])


# (start, end, children, success)
CASES: list[tuple[bool, bool, list[Spec], bool]] = [
    (True, True, [], F),
    (False, False, [], F),
    (False, False, ["CONN"], S),
    (False, True, ["CONN"], F),
    (True, False, ["CONN"], F),
    (True, True, ["CONN"], F),
    (False, False, ["CONN", "CONN"], F),
    (True, True, ["GEN"], S),
    (False, False, ["GEN"], F),
    (False, True, ["GEN"], F),
    (True, False, ["GEN"], F),
    (True, True, ["GEN", "GEN"], F),
    # init_forward
    (False, False, ["FW"], F),
    (True, True, ["FW"], F),
    (True, False, ["FW"], F),
    (False, False, ["FW", "BW"], F),
    (True, True, ["BW", "FW"], F),
    (False, True, ["FW"], S),
    (False, True, ["FW", "FW"], S),
    (True, True, ["GEN", "FW"], S),
    (True, True, ["BW", "GEN", "FW"], S),
    (False, True, ["ANY", "FW"], S),
    (False, True, ["FW", "ANY"], S),
    (True, False, ["ANY", "BW"], S),
    (True, False, ["BW", "ANY"], S),
    # init_backward
    (False, False, ["BW"], F),
    (True, True, ["BW"], F),
    (False, True, ["BW"], F),
    (True, False, ["BW"], S),
    (True, False, ["BW", "BW"], S),
    (True, True, ["BW", "GEN"], S),
    # interface_detection
    (False, True, ["ANY"], S),
    (True, False, ["ANY"], S),
    (True, True, ["GEN", "ANY"], S),
    (True, True, ["ANY", "GEN"], S),
    (True, True, ["ANY", "GEN", "ANY"], S),
    (False, False, ["ANY", "CONN", "ANY"], S),
    (False, False, ["CONN", "ANY"], S),
    (False, False, ["ANY", "CONN"], S),
    (False, True, ["ANY", "ANY"], S),
    (True, False, ["ANY", "ANY"], S),
    (True, True, ["ANY", "ANY"], F),
    (False, False, ["ANY", "ANY"], F),
    # nested_interface_detection
    (True, True, ["GEN", "ANY", ("serial", ["ANY", "ANY"]), "ANY"], S),
    (True, True, ["ANY", ("serial", ["ANY", "GEN", "ANY"]), "ANY"], S),
    (True, True, [("serial", ["GEN", "ANY"]), "ANY"], S),
    (True, True, ["GEN", "ANY", ("serial", ["ANY", "GEN", "ANY"]), "ANY"], F),
    # nested_parallel
    (True, True, ["GEN", ("alt", ["ANY", "ANY"])], S),
    (True, True, ["GEN", ("fb", ["ANY", "FW"])], S),
]


def _id(case: tuple[bool, bool, list[Spec], bool]) -> str:
    start, end, children, ok = case
    return f"{'T' if start else 'F'}{'T' if end else 'F'}-{children}-{'S' if ok else 'F'}"


@pytest.mark.parametrize("case", CASES, ids=[_id(c) for c in CASES])
def test_serial_interface_table(case: tuple[bool, bool, list[Spec], bool]) -> None:
    start, end, children, ok = case
    container = SerialContainer("serial", [build(c) for c in children])
    errors = resolve(container, start, end)
    assert (not errors) == ok, errors


def flags_of(stages: list[Stage]) -> list[object]:
    return [s.required_interface() for s in stages]


def test_resulting_flags_any_gen_any() -> None:
    container = SerialContainer("s", [build("ANY"), build("GEN"), build("ANY")])
    assert resolve(container, True, True) == []
    assert flags_of(container.children) == [PROPAGATE_BACKWARDS, GENERATE, PROPAGATE_FORWARDS]
    assert container.required_interface() == GENERATE


def test_resulting_flags_any_conn_any() -> None:
    container = SerialContainer("s", [build("ANY"), build("CONN"), build("ANY")])
    assert resolve(container, False, False) == []
    assert flags_of(container.children) == [PROPAGATE_FORWARDS, CONNECT, PROPAGATE_BACKWARDS]
    assert container.required_interface() == CONNECT


@pytest.mark.parametrize(
    ("start", "end", "flags"),
    [(False, True, PROPAGATE_FORWARDS), (True, False, PROPAGATE_BACKWARDS)],
)
def test_any_any_follow_the_container(start: bool, end: bool, flags: object) -> None:
    container = SerialContainer("s", [build("ANY"), build("ANY")])
    assert resolve(container, start, end) == []
    assert flags_of(container.children) == [flags, flags]
    assert container.required_interface() == flags


def test_keep_configured_propagator_interface_auto_flips() -> None:
    container = SerialContainer("s", [build("ANY")])
    assert resolve(container, False, True) == []
    assert container.children[0].required_interface() == PROPAGATE_FORWARDS
    assert resolve(container, False, True) == []
    assert container.children[0].required_interface() == PROPAGATE_FORWARDS
    assert resolve(container, True, False) == []
    assert container.children[0].required_interface() == PROPAGATE_BACKWARDS


@pytest.mark.parametrize(
    ("child", "first", "second", "flags"),
    [
        ("FW", (False, True), (True, False), PROPAGATE_FORWARDS),
        ("BW", (True, False), (False, True), PROPAGATE_BACKWARDS),
    ],
)
def test_keep_configured_propagator_interface_fixed(
    child: str, first: tuple[bool, bool], second: tuple[bool, bool], flags: object
) -> None:
    container = SerialContainer("s", [build(child)])
    assert resolve(container, *first) == []
    assert resolve(container, *second) != []
    assert container.children[0].required_interface() == flags


def test_container_flags_generate_and_forward() -> None:
    c = SerialContainer("s", [build("GEN"), build("FW")])
    assert resolve(c, True, True) == []
    assert c.required_interface() == GENERATE
    c = SerialContainer("s", [build("FW"), build("FW")])
    assert resolve(c, False, True) == []
    assert c.required_interface() == PROPAGATE_FORWARDS
