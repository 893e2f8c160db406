"""Interface: a stably sorted list of interface states, with change notifications."""

from __future__ import annotations

import bisect
import enum
from collections.abc import Callable, Iterator
from typing import TYPE_CHECKING

from taskc.core.state import InterfaceState, Priority, Status

if TYPE_CHECKING:
    from taskc.core.stage import Stage

__all__ = ["Interface", "Notify", "Update"]


class Update(enum.IntFlag):
    """What changed about a state, passed to an interface's notify callback (0 = new)."""

    NEW = 0
    STATUS = 1
    PRIORITY = 2


Notify = Callable[[InterfaceState, Update], None]
"""Called after a state was added (``Update.NEW``) or its priority changed."""


def _key(state: InterfaceState) -> tuple[int, int, float]:
    return state.priority.key


class Interface:
    """States sorted by priority (best first); equal priorities keep insertion order.

    Args:
        owner: The stage that pulls from this interface (None for sinks).
        notify: Called after each addition and each priority change.
        role: ``"starts"``, ``"ends"``, ``"pending"`` or ``"sink"``, for introspection.
    """

    __slots__ = ("_states", "notify", "owner", "role")

    def __init__(
        self, owner: Stage | None = None, notify: Notify | None = None, role: str = "pending"
    ) -> None:
        self._states: list[InterfaceState] = []
        self.owner = owner
        self.notify = notify
        self.role = role

    def __len__(self) -> int:
        return len(self._states)

    def __iter__(self) -> Iterator[InterfaceState]:
        return iter(list(self._states))

    def __contains__(self, state: object) -> bool:
        return any(s is state for s in self._states)

    def __repr__(self) -> str:
        return f"Interface({self.role}, {self._states!r})"

    @property
    def states(self) -> list[InterfaceState]:
        """The states, best first (a copy)."""
        return list(self._states)

    def front(self) -> InterfaceState | None:
        """The best state, or None when empty."""
        return self._states[0] if self._states else None

    def has_enabled_front(self) -> bool:
        """Whether the best state exists and is ENABLED."""
        return bool(self._states) and self._states[0].priority.status is Status.ENABLED

    def add(self, state: InterfaceState) -> None:
        """Insert ``state`` after all states of equal priority, then notify."""
        state.owner = self
        bisect.insort_right(self._states, state, key=_key)
        if self.notify is not None:
            self.notify(state, Update.NEW)

    def pop(self) -> InterfaceState:
        """Remove and return the best state (it keeps its priority; owner becomes None)."""
        state = self._states.pop(0)
        state.owner = None
        return state

    def remove(self, state: InterfaceState) -> None:
        """Remove ``state`` from the interface."""
        self._remove(state)
        state.owner = None

    def _remove(self, state: InterfaceState) -> None:
        key = state.priority.key
        i = bisect.bisect_left(self._states, key, key=_key)
        while i < len(self._states):
            if self._states[i] is state:
                del self._states[i]
                return
            i += 1
        for j, s in enumerate(self._states):  # priority changed behind our back
            if s is state:
                del self._states[j]
                return
        raise ValueError("state is not in this interface")

    def update_priority(self, state: InterfaceState, priority: Priority) -> None:
        """Change the priority of ``state`` (held here), re-sort and notify."""
        old = state.priority
        if priority == old:
            return
        self._remove(state)
        state.priority = priority
        bisect.insort_right(self._states, state, key=_key)
        if self.notify is not None:
            flags = Update.NEW
            if priority.status != old.status:
                flags |= Update.STATUS
            if (priority.depth, priority.cost) != (old.depth, old.cost):
                flags |= Update.PRIORITY
            self.notify(state, flags)


def set_priority(state: InterfaceState, priority: Priority) -> None:
    """Change a state's priority through its interface, or directly if it has none."""
    if state.owner is not None:
        state.owner.update_priority(state, priority)
    else:
        state.priority = priority
