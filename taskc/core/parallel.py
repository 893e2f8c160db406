"""Parallel containers (Alternatives) and the single-child Wrapper base."""

from __future__ import annotations

from typing import Any

from taskc.core.container import ContainerBase
from taskc.core.context import InitContext
from taskc.core.flags import END_IF_MASK, START_IF_MASK, InterfaceFlags, flow_symbols
from taskc.core.solution import Solution, WrappedSolution
from taskc.core.stage import Stage

__all__ = ["Alternatives", "ParallelContainerBase", "Wrapper"]


class ParallelContainerBase(ContainerBase):
    """Children that all share the container's interface.

    Resolution: each child resolves against the expected interface; a side the
    container was not told is taken from the first child that defines it; every
    child must then match exactly. Each external state is copied into every child's
    pull interface; each child solution is lifted as a ``WrappedSolution``.
    """

    kind = "parallel"

    def resolve_interface(self, expected: InterfaceFlags, ctx: InitContext) -> None:
        """Resolve all children against ``expected`` and check they agree."""
        mine = expected
        given = expected
        for child in self._children:
            child.resolve_interface(mine, ctx)
            got = child.required_interface()
            for mask in (START_IF_MASK, END_IF_MASK):
                if not mine & mask:
                    mine |= got & mask
            if got != mine:
                wrong = [m for m in (START_IF_MASK, END_IF_MASK) if got & m != mine & m]
                given_side = any(given & m for m in wrong)
                whose = "the expected one" if given_side else "that of its siblings"
                ctx.error(
                    child,
                    f"interface ({flow_symbols(got)}) does not match {whose} "
                    f"({flow_symbols(mine)})",
                )
            if got & InterfaceFlags.WRITES_PREV_END:
                child.prev_ends = self.pending_backward
            if got & InterfaceFlags.WRITES_NEXT_START:
                child.next_starts = self.pending_forward
        self._required = mine
        self.create_external_interfaces()

    def create_external_interfaces(self) -> None:
        """Pull interfaces whose states are copied into every child's."""
        mine = self._required
        if mine & InterfaceFlags.READS_START:
            targets = [c.starts for c in self._children if c.starts is not None]
            self.starts = self.make_pull_interface("starts", targets)
        if mine & InterfaceFlags.READS_END:
            targets = [c.ends for c in self._children if c.ends is not None]
            self.ends = self.make_pull_interface("ends", targets)

    def on_child_solution(self, child: Stage, solution: Solution) -> None:
        """Lift the child's solution unchanged (cost terms may transform it)."""
        self.lift_solution(WrappedSolution(solution), solution.start, solution.end)


class Alternatives(ParallelContainerBase):
    """All children work on every input; the union of their solutions is the result."""

    kind = "alternatives"

    def compute(self) -> None:
        """Every child that can compute does so once.

        MTC calls every child regardless (a quirk: a one-shot generator could run
        again); taskc asks ``can_compute`` first.
        """
        for child in self._children:
            if child.can_compute():
                child.run_compute()


class Wrapper(ParallelContainerBase):
    """A container with exactly one child whose solutions it lifts (or transforms).

    Subclasses override ``on_child_solution`` and call ``lift_solution`` (or
    ``spawn`` / ``send_forward`` / ``send_backward`` to emit solutions of their own).
    """

    kind = "wrapper"

    def __init__(self, name: str, stage: Stage | None = None, **kwargs: Any) -> None:
        super().__init__(name, (), **kwargs)
        if stage is not None:
            self.insert(stage)

    @property
    def child(self) -> Stage | None:
        """The wrapped stage."""
        return self._children[0] if self._children else None

    def insert(self, stage: Stage, before: int = -1) -> None:
        """Set the child.

        Raises:
            ValueError: There is a child already.
        """
        if self._children:
            raise ValueError(f"{self.path}: a wrapper holds a single child")
        super().insert(stage, before)

    def can_compute(self) -> bool:
        """Whether the child can compute."""
        child = self.child
        return child is not None and child.can_compute()

    def compute(self) -> None:
        """Compute the child."""
        child = self.child
        if child is not None:
            child.run_compute()
