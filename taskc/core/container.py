"""Container base: children, property inheritance, lifting solutions, pruning on failure."""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import Any

from taskc.core.context import InitContext
from taskc.core.flags import (
    CONNECT,
    PROPAGATE_BACKWARDS,
    PROPAGATE_FORWARDS,
    UNKNOWN,
    InterfaceFlags,
)
from taskc.core.interface import Interface, Update, set_priority
from taskc.core.pruning import set_status
from taskc.core.solution import Solution
from taskc.core.stage import Stage
from taskc.core.state import InterfaceState, Priority, Status

__all__ = ["ContainerBase"]


class ContainerBase(Stage):
    """A stage made of child stages.

    Args:
        name: The container's name.
        stages: Initial children, in order.
        pruning: Whether a child's failure disables the partial solutions it ends
            (default: inherited from the parent, False at the root).
        **kwargs: Passed on to ``Stage``.

    Attributes:
        pending_backward: Receives states the children push out of the start side.
        pending_forward: Receives states the children push out of the end side.
    """

    kind = "container"
    shields_failures = False
    """Whether pruning an internal copy may not spread to the external state."""

    def __init__(
        self,
        name: str,
        stages: Iterable[Stage] = (),
        *,
        pruning: bool | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(name, **kwargs)
        self._children: list[Stage] = []
        self._required: InterfaceFlags = UNKNOWN
        self.properties.declare(
            "pruning",
            bool,
            default=False,
            description="Disable partial solutions that a child's failure makes useless.",
        )
        self.properties.configure_init_from("parent", ["pruning"])
        if pruning is not None:
            self.properties.set("pruning", pruning)
        self.pruning_enabled = False
        self.pending_backward = Interface(None, role="pending")
        self.pending_forward = Interface(None, role="pending")
        for stage in stages:
            self.add(stage)

    # ---------------------------------------------------------------- children
    @property
    def children(self) -> list[Stage]:
        """The children, in order."""
        return list(self._children)

    def __len__(self) -> int:
        return len(self._children)

    def __iter__(self) -> Iterator[Stage]:
        return iter(list(self._children))

    def __getitem__(self, key: int | str) -> Stage:
        """A child by index (negative counts from the end) or by path.

        Raises:
            IndexError: No child at that index.
            KeyError: No stage at that path.
        """
        if isinstance(key, int):
            return self._children[key]
        found = self.find_child(key)
        if found is None:
            raise KeyError(f"{self.path}: no stage '{key}'")
        return found

    def add(self, *stages: Stage) -> None:
        """Append children."""
        for stage in stages:
            self.insert(stage)

    def insert(self, stage: Stage, before: int = -1) -> None:
        """Insert a child before index ``before``.

        ``-1`` (or any index past the end) appends, ``0`` prepends, ``-2`` inserts
        before the last child, ``-(n+1)`` prepends.

        Raises:
            ValueError: ``stage`` already has a parent.
        """
        if stage.parent is not None:
            raise ValueError(f"stage '{stage.name}' already belongs to '{stage.parent.path}'")
        n = len(self._children)
        if before >= 0:
            index = min(before, n)
        else:
            index = n + 1 + before
            if index < 0:
                index = n
        stage.parent = self
        self._children.insert(index, stage)

    def remove(self, stage: Stage | int) -> Stage:
        """Remove a child (by object or index) and return it."""
        child = self._children[stage] if isinstance(stage, int) else stage
        self._children.remove(child)
        child.parent = None
        return child

    def clear(self) -> None:
        """Remove all children."""
        for child in list(self._children):
            self.remove(child)

    def find_child(self, path: str) -> Stage | None:
        """The descendant at ``path`` (``"a/b/c"``), matching direct children first.

        A non-container child whose name matches the first part of a longer path is
        skipped, so ``"c/d"`` finds ``d`` inside the container ``c`` even if a
        primitive stage ``c`` precedes it.
        """
        first, _, rest = path.partition("/")
        for child in self._children:
            if child.name != first:
                continue
            if not rest:
                return child
            if isinstance(child, ContainerBase):
                found = child.find_child(rest)
                if found is not None:
                    return found
        return None

    def iter_stages(self) -> Iterator[Stage]:
        """This container and all descendants, depth first, in order."""
        yield self
        for child in self._children:
            if isinstance(child, ContainerBase):
                yield from child.iter_stages()
            else:
                yield child

    # --------------------------------------------------------------- lifecycle
    def required_interface(self) -> InterfaceFlags:
        """The interface resolved from the children."""
        return self._required

    def reset(self) -> None:
        """Reset this container and every descendant."""
        super().reset()
        self._required = UNKNOWN
        self.pending_backward = Interface(None, role="pending")
        self.pending_forward = Interface(None, role="pending")
        for child in self._children:
            child.reset()

    def init(self, ctx: InitContext) -> None:
        """Inherit properties, then initialize every child (errors are collected)."""
        super().init(ctx)
        self.pruning_enabled = bool(self.properties.get("pruning", False))
        if not self._children:
            ctx.error(self, "no children")
        for child in self._children:
            child.init(ctx)

    def can_compute(self) -> bool:
        """Whether any child can compute."""
        return any(child.can_compute() for child in self._children)

    # -------------------------------------------------------- child callbacks
    def on_child_solution(self, child: Stage, solution: Solution) -> None:
        """A child found a successful solution (override)."""
        raise NotImplementedError

    def on_child_failure(self, child: Stage, solution: Solution) -> None:
        """A child failed: with pruning on, disable the partial solutions it ends."""
        if not self.pruning_enabled:
            return
        prune_after_failure(child.required_interface(), solution)

    # ----------------------------------------------------------------- lifting
    def lift_solution(
        self,
        solution: Solution,
        internal_start: InterfaceState | None,
        internal_end: InterfaceState | None,
    ) -> None:
        """Make ``solution`` this container's, between the external states.

        Internal boundary states map to external ones: the external state an internal
        copy was made from, or a new external state (pushed to this container's
        neighbours) the first time an internal state reaches the boundary.
        """
        failed = solution.is_failure
        start, new_start = self._external_for(internal_start, failed)
        end, new_end = self._external_for(internal_end, failed)
        solution.creator = self
        solution.start = start
        solution.end = end
        self.apply_cost_term(solution)
        if not solution.is_failure:
            start.outgoing.append(solution)
            end.incoming.append(solution)
            if new_start and self.prev_ends is not None:
                start.initial_priority(solution.cost)
                self.prev_ends.add(start)
            if new_end and self.next_starts is not None:
                end.initial_priority(solution.cost)
                self.next_starts.add(end)
        self._new_solution(solution)

    @staticmethod
    def _external_for(internal: InterfaceState | None, failed: bool) -> tuple[InterfaceState, bool]:
        if internal is None:
            return InterfaceState(), False
        if internal.external is not None:
            return internal.external, False
        external = internal.copy()
        if not failed:
            internal.external = external
        return external, not failed

    # ------------------------------------------------- external -> internal copies
    def copy_into(self, external: InterfaceState, target: Interface) -> InterfaceState:
        """Feed a copy of an external state into a child's pull interface."""
        internal = external.copy()
        internal.priority = external.priority
        internal.external = external
        internal.shielded = self.shields_failures
        external.copies.append(internal)
        target.add(internal)
        return internal

    def make_pull_interface(self, role: str, targets: list[Interface]) -> Interface:
        """A pull interface whose states are copied into every interface of ``targets``."""

        def notify(state: InterfaceState, update: Update) -> None:
            if not update:
                for target in targets:
                    self.copy_into(state, target)
            elif update & Update.PRIORITY:
                mirror_priority(state)

        return Interface(self, notify, role=role)


def mirror_priority(external: InterfaceState) -> None:
    """Give the internal copies of ``external`` its depth and cost (keeping their status)."""
    p = external.priority
    for copy in external.copies:
        set_priority(copy, Priority(copy.priority.status, p.depth, p.cost))


def prune_after_failure(flags: InterfaceFlags, solution: Solution) -> None:
    """Disable what a failed solution of a stage with interface ``flags`` makes useless.

    A forward propagator's failure prunes its input state and the branch before it; a
    backward one's the branch after it; a Connecting failure parks both states
    (ARMED) with their branches pruned. Generator failures change nothing.
    """
    start, end = solution.start, solution.end
    if flags == PROPAGATE_FORWARDS and start is not None:
        set_status(start, False, Status.PRUNED)
    elif flags == PROPAGATE_BACKWARDS and end is not None:
        set_status(end, True, Status.PRUNED)
    elif flags == CONNECT:
        if start is not None:
            set_status(start, False, Status.ARMED)
        if end is not None:
            set_status(end, True, Status.ARMED)
