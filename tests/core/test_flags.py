"""Interface flags, inversion and flow symbols (mtc.md §0.1)."""

from __future__ import annotations

import pytest

from taskc.core import (
    CONNECT,
    GENERATE,
    PROPAGATE_BACKWARDS,
    PROPAGATE_FORWARDS,
    UNKNOWN,
    InterfaceFlags,
    arrow,
    flow_symbols,
    invert,
)

F = InterfaceFlags


def test_composites() -> None:
    assert F.READS_START | F.READS_END == CONNECT
    assert F.READS_START | F.WRITES_NEXT_START == PROPAGATE_FORWARDS
    assert F.READS_END | F.WRITES_PREV_END == PROPAGATE_BACKWARDS
    assert F.WRITES_PREV_END | F.WRITES_NEXT_START == GENERATE


def test_invert() -> None:
    assert invert(F.READS_START) == F.WRITES_NEXT_START
    assert invert(F.WRITES_PREV_END) == F.READS_END
    assert invert(F.READS_END) == F.WRITES_PREV_END
    assert invert(F.WRITES_NEXT_START) == F.READS_START
    assert invert(GENERATE) == CONNECT
    assert invert(PROPAGATE_FORWARDS) == PROPAGATE_FORWARDS
    assert invert(UNKNOWN) == UNKNOWN


@pytest.mark.parametrize(
    ("flags", "symbols", "arrow_"),
    [
        (GENERATE, "← →", "↕"),
        (CONNECT, "→ ←", "⤓"),
        (PROPAGATE_FORWARDS, "→ →", "↓"),
        (PROPAGATE_BACKWARDS, "← ←", "↑"),
        (UNKNOWN, "? ?", "?"),
        (F.READS_START | F.WRITES_PREV_END, "↔ ?", "?"),
    ],
)
def test_flow_symbols_and_arrows(flags: InterfaceFlags, symbols: str, arrow_: str) -> None:
    assert flow_symbols(flags) == symbols
    assert arrow(flags) == arrow_
