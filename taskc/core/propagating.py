"""Propagators: read a state on one side, plan, and send a new state to the other side."""

from __future__ import annotations

from itertools import islice
from typing import Any

from taskc.core.context import InitContext
from taskc.core.flags import (
    END_IF_MASK,
    PROPAGATE_BACKWARDS,
    PROPAGATE_FORWARDS,
    START_IF_MASK,
    UNKNOWN,
    Direction,
    InterfaceFlags,
    flow_symbols,
)
from taskc.core.interface import Interface
from taskc.core.jobs import Job
from taskc.core.properties import PropertyError
from taskc.core.solution import SubTrajectory
from taskc.core.stage import Stage
from taskc.core.state import InterfaceState

__all__ = ["PropagatingBackward", "PropagatingEitherWay", "PropagatingForward"]

_FLAGS = {Direction.FORWARD: PROPAGATE_FORWARDS, Direction.BACKWARD: PROPAGATE_BACKWARDS}


class PropagatingEitherWay(Stage):
    """A propagator whose direction is configured or resolved from its neighbours.

    With ``direction=None`` (MTC's AUTO) the direction follows the interface the
    container expects: forward if the start side reads or the end side writes,
    backward if the start side writes or the end side reads. It may change on each
    ``init``.

    Subclasses override ``compute_forward`` and/or ``compute_backward`` and answer
    with ``send_forward`` / ``send_backward``.

    Args:
        name: The stage's name.
        direction: FORWARD, BACKWARD, or None to resolve it from the neighbours.
        **kwargs: Passed on to ``Stage``.
    """

    kind = "propagator"

    def __init__(self, name: str, direction: Direction | None = None, **kwargs: Any) -> None:
        super().__init__(name, **kwargs)
        self.configured_direction: Direction | None = direction
        self._resolved: InterfaceFlags = UNKNOWN

    def restrict_direction(self, direction: Direction) -> None:
        """Fix the direction.

        Raises:
            ValueError: Another direction was configured already.
        """
        if self.configured_direction not in (None, direction):
            raise ValueError(
                f"{self.path}: cannot change the configured direction "
                f"{self.configured_direction.value} to {direction.value}"
            )
        self.configured_direction = direction

    @property
    def direction(self) -> Direction | None:
        """The configured or resolved direction (None while unresolved)."""
        if self._resolved == PROPAGATE_FORWARDS:
            return Direction.FORWARD
        if self._resolved == PROPAGATE_BACKWARDS:
            return Direction.BACKWARD
        return self.configured_direction

    def required_interface(self) -> InterfaceFlags:
        """The resolved interface, else the configured one, else UNKNOWN."""
        if self._resolved != UNKNOWN:
            return self._resolved
        if self.configured_direction is not None:
            return _FLAGS[self.configured_direction]
        return UNKNOWN

    def reset(self) -> None:
        """Also forget the resolved direction."""
        super().reset()
        self._resolved = UNKNOWN

    def resolve_interface(self, expected: InterfaceFlags, ctx: InitContext) -> None:
        """Pick the direction from ``expected`` and create the matching pull interface."""
        wanted = _direction_for(expected)
        chosen = self.configured_direction or wanted
        if expected == UNKNOWN:
            ctx.error(self, "cannot resolve the propagation direction: no neighbour imposes one")
        elif wanted is None:
            ctx.error(
                self,
                f"a propagator cannot provide the expected interface ({flow_symbols(expected)})",
            )
        elif self.configured_direction is not None and self.configured_direction != wanted:
            mine = flow_symbols(_FLAGS[self.configured_direction])
            ctx.error(
                self,
                f"configured {self.configured_direction.value} interface ({mine}) does not "
                f"match the expected one ({flow_symbols(expected)})",
            )
        if chosen is None:
            return
        self._resolved = _FLAGS[chosen]
        if chosen is Direction.FORWARD:
            self.starts, self.ends = Interface(self, role="starts"), None
        else:
            self.starts, self.ends = None, Interface(self, role="ends")

    def can_compute(self) -> bool:
        """Whether the best state of a pull interface is ENABLED."""
        starts, ends = self.starts, self.ends
        return (starts is not None and starts.has_enabled_front()) or (
            ends is not None and ends.has_enabled_front()
        )

    def compute(self) -> None:
        """Process the best start state (forward) and the best end state (backward)."""
        starts, ends = self.starts, self.ends
        if starts is not None and starts.has_enabled_front():
            state = starts.pop()
            self.run_job(Job("forward", (state,)))
        if ends is not None and ends.has_enabled_front():
            state = ends.pop()
            self.run_job(Job("backward", (state,)))

    def upcoming_jobs(self, limit: int | None = None) -> list[Job]:
        """One job per ENABLED state in the pull interface, best first (at most ``limit``)."""
        jobs: list[Job] = []
        for interface, kind in ((self.starts, "forward"), (self.ends, "backward")):
            if interface is not None:
                ready = (s for s in interface if s.enabled)
                jobs.extend(Job(kind, (s,)) for s in islice(ready, limit))
        return jobs

    def execute_job(self, job: Job) -> None:
        """Propagate the job's state: inherit its properties, then compute that way."""
        (state,) = job.states
        forward = job.kind == "forward"
        if self._init_from(state, forward=forward):
            if forward:
                self.compute_forward(state)
            else:
                self.compute_backward(state)

    def _init_from(self, state: InterfaceState, *, forward: bool) -> bool:
        try:
            self.properties.perform_init_from("interface", state.properties)
        except PropertyError as exc:
            failure = SubTrajectory.failure(exc.message)
            other = state.copy()
            if forward:
                self.send_forward(state, other, failure)
            else:
                self.send_backward(other, state, failure)
            return False
        return True

    def compute_forward(self, start: InterfaceState) -> None:
        """Plan from ``start``; answer with ``send_forward(start, new_end, solution)``."""
        raise NotImplementedError(f"{type(self).__name__} does not propagate forward")

    def compute_backward(self, end: InterfaceState) -> None:
        """Plan towards ``end``; answer with ``send_backward(new_start, end, solution)``."""
        raise NotImplementedError(f"{type(self).__name__} does not propagate backward")


class PropagatingForward(PropagatingEitherWay):
    """A propagator that only works forward (``→ →``)."""

    def __init__(self, name: str, **kwargs: Any) -> None:
        super().__init__(name, Direction.FORWARD, **kwargs)


class PropagatingBackward(PropagatingEitherWay):
    """A propagator that only works backward (``← ←``)."""

    def __init__(self, name: str, **kwargs: Any) -> None:
        super().__init__(name, Direction.BACKWARD, **kwargs)


def _direction_for(expected: InterfaceFlags) -> Direction | None:
    start, end = expected & START_IF_MASK, expected & END_IF_MASK
    if start == InterfaceFlags.READS_START or end == InterfaceFlags.WRITES_NEXT_START:
        return Direction.FORWARD
    if start == InterfaceFlags.WRITES_PREV_END or end == InterfaceFlags.READS_END:
        return Direction.BACKWARD
    return None
