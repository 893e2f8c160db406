"""Connecting stages: join pairs of states from their start and end interfaces."""

from __future__ import annotations

from itertools import islice
from typing import Any

from taskc.core.context import InitContext
from taskc.core.flags import CONNECT, InterfaceFlags
from taskc.core.interface import Interface, Update
from taskc.core.jobs import Job
from taskc.core.pruning import set_status
from taskc.core.stage import Stage
from taskc.core.state import InterfaceState, Status

__all__ = ["Connecting", "StatePair", "scenes_compatible"]


def scenes_compatible(a: Any, b: Any) -> bool:
    """Default compatibility: ``a.is_compatible(b)`` if the scene has it, else ``a == b``."""
    check = getattr(a, "is_compatible", None)
    if callable(check):
        return bool(check(b))
    return bool(a == b)


class StatePair:
    """A pending (start, end) pair of a Connecting stage."""

    __slots__ = ("end", "seq", "start")

    def __init__(self, start: InterfaceState, end: InterfaceState, seq: int) -> None:
        self.start = start
        self.end = end
        self.seq = seq

    def key(self) -> tuple[int, int, float, int]:
        """Sort key: both enabled first, then larger depth sum, lower cost sum, FIFO."""
        a, b = self.start.priority, self.end.priority
        disabled = 0 if a.status is Status.ENABLED and b.status is Status.ENABLED else 1
        return (disabled, -(a.depth + b.depth), a.cost + b.cost, self.seq)

    def __repr__(self) -> str:
        return f"StatePair({self.start!r}, {self.end!r})"


def _pair_key(pair: StatePair) -> tuple[int, int, float, int]:
    return pair.key()


class Connecting(Stage):
    """A stage with interface CONNECT (``→ ←``): it plans between two given states.

    Every compatible (start, end) pair is attempted exactly once, best pair first.
    Subclasses implement ``compute_pair`` and answer with ``connect_states``;
    ``compatible`` may be overridden (default: ``scenes_compatible`` of the scenes).
    """

    kind = "connecting"

    def __init__(self, name: str, **kwargs: Any) -> None:
        super().__init__(name, **kwargs)
        self._pending: list[StatePair] = []  # sorted descending: best pair last
        self._dirty = False
        self._seq = 0

    def required_interface(self) -> InterfaceFlags:
        """Always CONNECT."""
        return CONNECT

    def reset(self) -> None:
        """Also forget pending pairs."""
        super().reset()
        self._pending = []
        self._dirty = False
        self._seq = 0

    def resolve_interface(self, expected: InterfaceFlags, ctx: InitContext) -> None:
        """Create both pull interfaces."""
        self.starts = Interface(self, self._on_start_state, role="starts")
        self.ends = Interface(self, self._on_end_state, role="ends")

    @property
    def pending_pairs(self) -> list[StatePair]:
        """Pairs not yet attempted, best first."""
        self._sort()
        return list(reversed(self._pending))

    def compatible(self, start: InterfaceState, end: InterfaceState) -> bool:
        """Whether ``start`` and ``end`` may be connected at all."""
        return scenes_compatible(start.scene, end.scene)

    def add_pending_pair(self, start: InterfaceState, end: InterfaceState) -> None:
        """Queue a pair for attempting (also used by Fallbacks to hand a pair on)."""
        self._seq += 1
        self._pending.append(StatePair(start, end, self._seq))
        self._dirty = True

    def _sort(self) -> None:
        if self._dirty:
            self._pending.sort(key=_pair_key, reverse=True)
            self._dirty = False

    def can_compute(self) -> bool:
        """Whether the best pending pair has both states ENABLED."""
        if not self._pending:
            return False
        self._sort()
        best = self._pending[-1]
        return best.start.enabled and best.end.enabled

    def compute(self) -> None:
        """Attempt the best pending pair."""
        self._sort()
        pair = self._pending.pop()
        self.run_job(Job("pair", (pair.start, pair.end), token=pair))

    def upcoming_jobs(self, limit: int | None = None) -> list[Job]:
        """One job per pending pair with both states ENABLED, best first (at most ``limit``)."""
        self._sort()
        ready = (p for p in reversed(self._pending) if p.start.enabled and p.end.enabled)
        return [Job("pair", (p.start, p.end), token=p) for p in islice(ready, limit)]

    def execute_job(self, job: Job) -> None:
        """Connect the job's pair of states."""
        start, end = job.states
        self.compute_pair(start, end)

    def compute_pair(self, start: InterfaceState, end: InterfaceState) -> None:
        """Connect ``start`` to ``end`` (override); answer with ``connect_states``."""
        raise NotImplementedError

    def has_pending_partner(self, state: InterfaceState, *, start_side: bool) -> bool:
        """Whether a pending pair holds ``state`` with an ENABLED partner."""
        if start_side:
            return any(p.start is state and p.end.enabled for p in self._pending)
        return any(p.end is state and p.start.enabled for p in self._pending)

    def _pruning(self) -> bool:
        parent = self.parent
        return parent is not None and parent.pruning_enabled

    def _on_start_state(self, state: InterfaceState, update: Update) -> None:
        self._on_state(state, update, self.ends, start_side=True)

    def _on_end_state(self, state: InterfaceState, update: Update) -> None:
        self._on_state(state, update, self.starts, start_side=False)

    def _on_state(
        self,
        state: InterfaceState,
        update: Update,
        opposite: Interface | None,
        *,
        start_side: bool,
    ) -> None:
        if update:
            self._dirty = True
            return
        pruning = self._pruning()
        have_enabled = False
        for other in list(opposite or ()):
            start, end = (state, other) if start_side else (other, state)
            if not self.compatible(start, end):
                continue
            if pruning and other.status is Status.ARMED:
                set_status(other, start_side, Status.ENABLED)
            if other.enabled:
                have_enabled = True
            self.add_pending_pair(start, end)
        if pruning and not have_enabled:
            set_status(state, not start_side, Status.ARMED)
