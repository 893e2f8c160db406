"""Interface states: a scene snapshot with properties, its solutions and its priority."""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from taskc.core.interface import Interface
    from taskc.core.solution import Solution

__all__ = ["InterfaceState", "Priority", "Status"]


class Status(enum.IntEnum):
    """Whether a state is worked on: ENABLED < ARMED < PRUNED (enabled states sort first).

    ARMED marks the first state of a branch parked by pruning (a Connecting stage may
    re-enable it); PRUNED marks the states behind it.
    """

    ENABLED = 0
    ARMED = 1
    PRUNED = 2


@dataclass(frozen=True, slots=True)
class Priority:
    """The rank of a state in its interface: ``(status, depth, cost)``.

    Smaller sorts first: enabled before armed before pruned, then deeper partial
    solutions first (depth-first search), then cheaper ones.

    Attributes:
        status: ENABLED, ARMED or PRUNED.
        depth: Number of solutions on the longest known partial path through the state.
        cost: Accumulated cost of that path.
    """

    status: Status = Status.ENABLED
    depth: int = 0
    cost: float = 0.0

    @property
    def key(self) -> tuple[int, int, float]:
        """The sort key (smaller is better)."""
        return (int(self.status), -self.depth, self.cost)

    @property
    def enabled(self) -> bool:
        """Whether the status is ENABLED."""
        return self.status is Status.ENABLED

    def __lt__(self, other: Priority) -> bool:
        return self.key < other.key

    def __le__(self, other: Priority) -> bool:
        return self.key <= other.key

    def with_status(self, status: Status) -> Priority:
        """The same depth and cost with another status."""
        return Priority(status, self.depth, self.cost)


class InterfaceState:
    """A state in an interface between stages: scene, properties, solutions, priority.

    The scene is opaque to the core (any object; a snapshot that must not be mutated).
    States are compared by identity.

    Attributes:
        scene: The scene snapshot (opaque).
        properties: Named values travelling with the state (e.g. ``target_pose``).
        incoming: Solutions ending in this state.
        outgoing: Solutions starting from this state.
        priority: The state's rank in its interface.
        owner: The interface holding the state, or None (not yet added, or consumed).
        external: For a container's internal state, the container's external state it
            stands for (a copy fed into a child, or the state it was lifted to).
        copies: For a container's external state, the internal copies fed to children.
        shielded: For an internal copy, whether disabling it must not spread to its
            external state (Fallbacks: a later child may still succeed on it).
    """

    __slots__ = (
        "__weakref__",
        "copies",
        "external",
        "incoming",
        "outgoing",
        "owner",
        "priority",
        "properties",
        "scene",
        "shielded",
    )

    def __init__(self, scene: Any = None, properties: dict[str, Any] | None = None) -> None:
        self.scene: Any = scene
        self.properties: dict[str, Any] = dict(properties) if properties else {}
        self.incoming: list[Solution] = []
        self.outgoing: list[Solution] = []
        self.priority: Priority = Priority()
        self.owner: Interface | None = None
        self.external: InterfaceState | None = None
        self.copies: list[InterfaceState] = []
        self.shielded = False

    def __repr__(self) -> str:
        p = self.priority
        return f"InterfaceState({p.status.name}, depth={p.depth}, cost={p.cost:g})"

    @property
    def status(self) -> Status:
        """The state's status (part of its priority)."""
        return self.priority.status

    @property
    def enabled(self) -> bool:
        """Whether the state is ENABLED."""
        return self.priority.status is Status.ENABLED

    def copy(self) -> InterfaceState:
        """A new state with the same scene, a copy of the properties, no solutions."""
        return InterfaceState(self.scene, self.properties)

    def solutions_towards(self, forward: bool) -> list[Solution]:
        """Outgoing solutions if ``forward``, else incoming ones."""
        return self.outgoing if forward else self.incoming

    def initial_priority(self, cost: float) -> None:
        """Set the priority of a freshly sent state: depth 1, the solution's cost."""
        self.priority = Priority(self.priority.status, 1, cost if math.isfinite(cost) else 0.0)
