"""Serial container: children run in sequence; full paths through all of them are solutions."""

from __future__ import annotations

import itertools
from typing import Any

from taskc.core.container import ContainerBase
from taskc.core.context import InitContext
from taskc.core.flags import (
    END_IF_MASK,
    START_IF_MASK,
    UNKNOWN,
    InterfaceFlags,
    invert,
    side_symbol,
)
from taskc.core.interface import set_priority
from taskc.core.solution import Solution, SolutionSequence
from taskc.core.stage import Stage
from taskc.core.state import InterfaceState, Priority

__all__ = ["SerialContainer"]

_Path = tuple[list[Solution], float]


class SerialContainer(ContainerBase):
    """Children in temporal order, e.g. ``GEN FW* CONN BW* GEN``.

    Interface resolution: the first child gets the start side the container is expected
    to have; every later child gets the start side its predecessor's end side
    implies; the container's interface is the first child's start side plus the last
    child's end side. A new child solution is combined with every partial path before
    and after it; each path through all children becomes one ``SolutionSequence``
    (cost = sum), and states on partial paths get the depth and cost of the path so
    that the search completes deep partial solutions first.
    """

    kind = "serial"

    def __init__(self, name: str, stages: Any = (), **kwargs: Any) -> None:
        super().__init__(name, stages, **kwargs)
        self._index: dict[Stage, int] = {}

    def init(self, ctx: InitContext) -> None:
        """Initialize and index the children."""
        super().init(ctx)
        self._index = {child: i for i, child in enumerate(self._children)}

    def resolve_interface(self, expected: InterfaceFlags, ctx: InitContext) -> None:
        """Resolve the children's interfaces left to right and wire them together."""
        children = self._children
        if not children:
            return
        if not expected & START_IF_MASK:
            ctx.error(self, "the start interface is unknown: nothing precedes this container")
            return
        first, last = children[0], children[-1]
        first.resolve_interface(expected & START_IF_MASK, ctx)
        if first.required_interface() & InterfaceFlags.WRITES_PREV_END:
            first.prev_ends = self.pending_backward
        _validate_side(first, expected, START_IF_MASK, ctx)
        for prev, child in itertools.pairwise(children):
            child.resolve_interface(invert(prev.required_interface()) & START_IF_MASK, ctx)
            _connect(prev, child, ctx)
        if last.required_interface() & InterfaceFlags.WRITES_NEXT_START:
            last.next_starts = self.pending_forward
        _validate_side(last, expected, END_IF_MASK, ctx)
        self._required = (first.required_interface() & START_IF_MASK) | (
            last.required_interface() & END_IF_MASK
        )
        self.starts = (
            self.make_pull_interface("starts", [first.starts]) if first.starts is not None else None
        )
        self.ends = self.make_pull_interface("ends", [last.ends]) if last.ends is not None else None

    def compute(self) -> None:
        """One pass: every child that can compute does so once, in order."""
        for child in self._children:
            if child.can_compute():
                child.run_compute()

    def on_child_solution(self, child: Stage, solution: Solution) -> None:
        """Combine ``solution`` with all partial paths before and after it."""
        index = self._index[child]
        n = len(self._children)
        before = _paths(solution.start, index, forward=False)
        after = _paths(solution.end, n - 1 - index, forward=True)
        for prefix, prefix_cost in before:
            for suffix, suffix_cost in after:
                depth = len(prefix) + 1 + len(suffix)
                cost = prefix_cost + solution.cost + suffix_cost
                if depth == n:
                    trace = [*reversed(prefix), solution, *suffix]
                    sequence = SolutionSequence(trace, cost)
                    self.lift_solution(sequence, trace[0].start, trace[-1].end)
                else:
                    _promote(prefix, solution, suffix, Priority(depth=depth, cost=cost))


def _paths(state: InterfaceState | None, max_len: int, *, forward: bool) -> list[_Path]:
    """Every maximal chain of solutions from ``state`` (at most ``max_len`` long)."""
    if state is None or max_len == 0:
        return [([], 0.0)]
    nexts = state.outgoing if forward else state.incoming
    if not nexts:
        return [([], 0.0)]
    result: list[_Path] = []
    for solution in nexts:
        nxt = solution.end if forward else solution.start
        for tail, tail_cost in _paths(nxt, max_len - 1, forward=forward):
            result.append(([solution, *tail], solution.cost + tail_cost))
    return result


def _promote(
    prefix: list[Solution], current: Solution, suffix: list[Solution], priority: Priority
) -> None:
    """Raise the priority of every state on a partial path to the path's depth and cost."""
    states: list[InterfaceState | None] = [current.start, current.end]
    states.extend(s.start for s in prefix)
    states.extend(s.end for s in suffix)
    for state in states:
        if state is None:
            continue
        old = state.priority
        if (-priority.depth, priority.cost) < (-old.depth, old.cost):
            set_priority(state, Priority(old.status, priority.depth, priority.cost))


def _validate_side(
    child: Stage, expected: InterfaceFlags, mask: InterfaceFlags, ctx: InitContext
) -> None:
    wanted = expected & mask
    if wanted == UNKNOWN:
        return
    have = child.required_interface() & mask
    if have != wanted:
        side = "start" if mask == START_IF_MASK else "end"
        ctx.error(
            child,
            f"{side} interface ({side_symbol(have, mask)}) does not match its container's "
            f"({side_symbol(wanted, mask)})",
        )


def _connect(prev: Stage, child: Stage, ctx: InitContext) -> None:
    p, c = prev.required_interface(), child.required_interface()
    if p & InterfaceFlags.WRITES_NEXT_START and c & InterfaceFlags.READS_START:
        prev.next_starts = child.starts
    elif p & InterfaceFlags.READS_END and c & InterfaceFlags.WRITES_PREV_END:
        child.prev_ends = prev.ends
    else:
        ctx.error(
            child,
            f"start interface ({side_symbol(c, START_IF_MASK)}) cannot connect to the end "
            f"interface ({side_symbol(p, END_IF_MASK)}) of the previous stage '{prev.name}'",
        )
