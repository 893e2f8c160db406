"""Interface flags: which sides of a stage read or write interface states, and their symbols."""

from __future__ import annotations

import enum

__all__ = [
    "CONNECT",
    "END_IF_MASK",
    "GENERATE",
    "PROPAGATE_BACKWARDS",
    "PROPAGATE_FORWARDS",
    "START_IF_MASK",
    "UNKNOWN",
    "Direction",
    "InterfaceFlags",
    "arrow",
    "flow_symbols",
    "invert",
    "kind_name",
    "side_symbol",
]


class InterfaceFlags(enum.IntFlag):
    """The four interface capabilities of a stage (MTC's ``InterfaceFlags``).

    ``READS_START``: the stage pulls states from its start interface (fed by the
    previous stage). ``READS_END``: it pulls states from its end interface (fed by the
    next stage). ``WRITES_NEXT_START``: it pushes states into the next stage's start
    interface. ``WRITES_PREV_END``: it pushes states into the previous stage's end
    interface.
    """

    UNKNOWN = 0
    READS_START = 0x01
    READS_END = 0x02
    WRITES_NEXT_START = 0x04
    WRITES_PREV_END = 0x08


UNKNOWN = InterfaceFlags.UNKNOWN
CONNECT = InterfaceFlags.READS_START | InterfaceFlags.READS_END
PROPAGATE_FORWARDS = InterfaceFlags.READS_START | InterfaceFlags.WRITES_NEXT_START
PROPAGATE_BACKWARDS = InterfaceFlags.READS_END | InterfaceFlags.WRITES_PREV_END
GENERATE = InterfaceFlags.WRITES_PREV_END | InterfaceFlags.WRITES_NEXT_START
START_IF_MASK = InterfaceFlags.READS_START | InterfaceFlags.WRITES_PREV_END
"""The start side of an interface."""
END_IF_MASK = InterfaceFlags.READS_END | InterfaceFlags.WRITES_NEXT_START
"""The end side of an interface."""

_INVERSE = {
    InterfaceFlags.READS_START: InterfaceFlags.WRITES_NEXT_START,
    InterfaceFlags.WRITES_NEXT_START: InterfaceFlags.READS_START,
    InterfaceFlags.READS_END: InterfaceFlags.WRITES_PREV_END,
    InterfaceFlags.WRITES_PREV_END: InterfaceFlags.READS_END,
}


class Direction(enum.Enum):
    """Direction of state flow: FORWARD follows time (start to end), BACKWARD reverses it."""

    FORWARD = "forward"
    BACKWARD = "backward"

    @property
    def opposite(self) -> Direction:
        """The other direction."""
        return Direction.BACKWARD if self is Direction.FORWARD else Direction.FORWARD


def invert(flags: InterfaceFlags) -> InterfaceFlags:
    """What a neighbour must offer to match ``flags`` (reads become writes and vice versa)."""
    result = UNKNOWN
    for flag, inverse in _INVERSE.items():
        if flags & flag:
            result |= inverse
    return result


def side_symbol(flags: InterfaceFlags, side: InterfaceFlags) -> str:
    """The flow symbol of one side (``START_IF_MASK`` or ``END_IF_MASK``) of ``flags``.

    Start side: reads ``→``, writes ``←``; end side: reads ``←``, writes ``→``; both
    ``↔``; neither ``?``.
    """
    part = flags & side
    if side == START_IF_MASK:
        reads, writes = InterfaceFlags.READS_START, InterfaceFlags.WRITES_PREV_END
        reads_sym, writes_sym = "→", "←"
    else:
        reads, writes = InterfaceFlags.READS_END, InterfaceFlags.WRITES_NEXT_START
        reads_sym, writes_sym = "←", "→"
    if part == reads | writes:
        return "↔"
    if part == reads:
        return reads_sym
    if part == writes:
        return writes_sym
    return "?"


def flow_symbols(flags: InterfaceFlags) -> str:
    """Both sides' symbols, e.g. ``"← →"`` for GENERATE and ``"→ ←"`` for CONNECT."""
    return f"{side_symbol(flags, START_IF_MASK)} {side_symbol(flags, END_IF_MASK)}"


def arrow(flags: InterfaceFlags) -> str:
    """One-character arrow for tree views: ↓ forward, ↑ backward, ↕ generator, ⤓ connect.

    ``?`` for anything else (unresolved or invalid).
    """
    arrows = {
        PROPAGATE_FORWARDS: "↓",
        PROPAGATE_BACKWARDS: "↑",
        GENERATE: "↕",
        CONNECT: "⤓",
    }
    return arrows.get(flags, "?")


def kind_name(flags: InterfaceFlags) -> str:
    """A readable name of a complete interface: generate, connect, forward, backward."""
    names = {
        GENERATE: "generator",
        CONNECT: "connecting",
        PROPAGATE_FORWARDS: "forward",
        PROPAGATE_BACKWARDS: "backward",
    }
    return names.get(flags, flow_symbols(flags))
