"""Helpers shared by the task-engine tests."""

from __future__ import annotations

from collections.abc import Callable

from taskc.core import (
    CONNECT,
    GENERATE,
    PROPAGATE_BACKWARDS,
    PROPAGATE_FORWARDS,
    InitContext,
    InterfaceFlags,
    Stage,
    Task,
)
from taskc.testing import (
    BackwardMockup,
    ConnectMockup,
    ForwardMockup,
    GeneratorMockup,
    PropagatorMockup,
)

MAKERS: dict[str, Callable[[], Stage]] = {
    "GEN": lambda: GeneratorMockup(),
    "FW": lambda: ForwardMockup(),
    "BW": lambda: BackwardMockup(),
    "ANY": lambda: PropagatorMockup(),
    "CONN": lambda: ConnectMockup(),
}


def expected_flags(start: bool, end: bool) -> InterfaceFlags:
    """MTC's validateInit: start=True means the container writes its previous end."""
    s = InterfaceFlags.WRITES_PREV_END if start else InterfaceFlags.READS_START
    e = InterfaceFlags.WRITES_NEXT_START if end else InterfaceFlags.READS_END
    return s | e


FLAG_NAMES = {
    GENERATE: "GEN",
    CONNECT: "CONN",
    PROPAGATE_FORWARDS: "FW",
    PROPAGATE_BACKWARDS: "BW",
}


def resolve(container: Stage, start: bool, end: bool) -> list[tuple[str, str]]:
    """Init and resolve a stand-alone container as if connected; return the errors."""
    ctx = InitContext()
    container.init(ctx)
    container.resolve_interface(expected_flags(start, end), ctx)
    return ctx.errors


def costs(task: Task) -> list[float]:
    return [s.cost for s in task.solutions]
