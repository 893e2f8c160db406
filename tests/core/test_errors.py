"""Init errors: stage paths, flow symbols, and every error of a tree reported at once."""

from __future__ import annotations

import pytest

from taskc.core import Alternatives, LimitSolutions, Merger, SerialContainer, Task
from taskc.errors import InitError
from taskc.testing import (
    BackwardMockup,
    ConnectMockup,
    ForwardMockup,
    GeneratorMockup,
    MonitoringGeneratorMockup,
    PropagatorMockup,
)


def init_errors(task: Task) -> list[tuple[str, str]]:
    with pytest.raises(InitError) as info:
        task.init()
    return info.value.errors


def test_moveto_after_connect_resolves_backward_and_mismatches_end() -> None:
    """mtc.md §2.2 troubleshooting example: current state → connect → move to."""
    t = Task(
        stages=[
            GeneratorMockup(name="current"),
            ConnectMockup(name="connect"),
            PropagatorMockup(name="moveto"),
        ]
    )
    assert init_errors(t) == [
        ("task/moveto", "end interface (←) does not match its container's (→)")
    ]


def test_nested_error_names_the_full_path_and_symbols() -> None:
    pick = SerialContainer("pick", [GeneratorMockup(name="grasp"), BackwardMockup(name="approach")])
    t = Task(stages=[pick])
    errors = init_errors(t)
    assert (
        "task/pick/approach",
        "configured backward interface (← ←) does not match the expected one (→ ?)",
    ) in errors
    assert (
        "task/pick/approach",
        "start interface (←) cannot connect to the end interface (→) of the previous stage 'grasp'",
    ) in errors
    text = str(InitError(errors))  # one line per error, "path: message"
    assert text.splitlines()[0].startswith("task/pick/approach: ")


def test_parallel_children_must_agree() -> None:
    alt = Alternatives("alt", [ForwardMockup(name="fw"), BackwardMockup(name="bw")])
    t = Task(stages=[GeneratorMockup(), alt])
    errors = init_errors(t)
    assert ("task/alt/bw", "interface (← ←) does not match the expected one (→ →)") in errors


def test_parallel_sibling_mismatch_wording() -> None:
    alt = Alternatives("alt", [PropagatorMockup(name="any"), ConnectMockup(name="conn")])
    t = Task(stages=[GeneratorMockup(), ForwardMockup(), alt, GeneratorMockup()])
    errors = init_errors(t)
    assert any(path == "task/alt/conn" and "(→ ←)" in msg for path, msg in errors), errors


def test_all_errors_of_a_tree_are_reported_together() -> None:
    t = Task(
        stages=[
            GeneratorMockup(name="start"),
            SerialContainer("empty"),
            LimitSolutions("limit", ForwardMockup()),
            MonitoringGeneratorMockup(name="monitor"),
            GeneratorMockup(name="second generator"),
        ]
    )
    errors = init_errors(t)
    paths = [p for p, _ in errors]
    assert "task/empty" in paths
    assert "task/limit" in paths
    assert "task/monitor" in paths
    assert ("task/empty", "no children") in errors
    assert ("task/monitor", "no monitored stage defined") in errors
    assert len(errors) >= 4
    text = str(InitError(errors))
    assert "task/empty: no children" in text
    assert "task/monitor: no monitored stage defined" in text


def test_two_generators_in_a_row() -> None:
    t = Task(stages=[GeneratorMockup(name="a"), GeneratorMockup(name="b")])
    assert init_errors(t) == [
        (
            "task/b",
            "start interface (←) cannot connect to the end interface (→) of the previous stage 'a'",
        )
    ]


def test_merger_rejects_generators_and_connecting() -> None:
    t = Task(stages=[Merger("m", [GeneratorMockup(), GeneratorMockup()])])
    assert ("task/m", "a Merger cannot merge generators (yet)") in init_errors(t)
    t = Task(
        stages=[
            GeneratorMockup(),
            Merger("m", [ConnectMockup(), ConnectMockup()]),
            GeneratorMockup(),
        ]
    )
    assert any("cannot merge connecting" in m for _, m in init_errors(t))


def test_valid_tree_has_no_errors() -> None:
    t = Task(
        stages=[
            GeneratorMockup(),
            ForwardMockup(),
            ConnectMockup(),
            BackwardMockup(),
            GeneratorMockup(),
        ]
    )
    t.init()
