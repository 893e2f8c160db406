"""Pruning: disable (and re-enable) whole branches of partial solutions.

When a stage fails on a state, nothing downstream (or upstream) of that state can
be part of a full solution any more unless another path exists, so those states are
disabled: the first of a parked branch is ARMED (a Connecting stage may re-enable it
when a new partner arrives), the states behind it are PRUNED. A state is left alone
while it still has a way forward in the direction that died: another enabled
solution, a pending pair of a Connecting stage, or an enabled copy inside a
container. Status changes cross container boundaries: into the internal copies of an
external state, and out from an internal boundary state to its external state
(except, for disabling, out of a Fallbacks child: the next child may still succeed
on that state; Fallbacks reports its own failure once all children failed).
"""

from __future__ import annotations

from taskc.core.interface import set_priority
from taskc.core.state import InterfaceState, Status

__all__ = ["has_alternatives", "set_status"]


def has_alternatives(state: InterfaceState, forward: bool) -> bool:
    """Whether ``state`` still has a way to be completed on the side that died.

    A downstream traversal (``forward``) reaches a state whose way towards the start
    is what it disables, so the state survives if it has another incoming solution
    from an enabled state, a pending pair as the end of a Connecting stage with an
    enabled partner, or (as a container's external end state) an enabled internal
    copy. An upstream traversal checks the mirror images: outgoing solutions,
    pending pairs as a start, copies of an external start state.

    Args:
        state: The state about to be disabled.
        forward: Whether the traversal runs downstream.
    """
    if forward:
        if any(s.start is not None and s.start.enabled for s in state.incoming):
            return True
        role = "ends"
    else:
        if any(s.end is not None and s.end.enabled for s in state.outgoing):
            return True
        role = "starts"
    owner = state.owner
    if owner is None or owner.role != role:
        return False
    if any(c.enabled for c in state.copies):
        return True
    stage = owner.owner
    return stage is not None and stage.has_pending_partner(state, start_side=not forward)


def set_status(state: InterfaceState, forward: bool, status: Status) -> None:
    """Set the status of ``state`` and propagate it along its branch.

    Args:
        state: Where the change starts.
        forward: Propagate downstream (through outgoing solutions) if True, else
            upstream (through incoming solutions).
        status: ENABLED re-enables the whole branch; ARMED parks ``state`` and prunes
            the states behind it; PRUNED prunes all. Disabling stops at states that
            have alternatives (see ``has_alternatives``); ARMED is never downgraded to
            PRUNED.
    """
    current = state.priority.status
    if current == status:
        return
    if status is Status.PRUNED and current is Status.ARMED:
        return
    if status is not Status.ENABLED and has_alternatives(state, forward):
        return
    set_priority(state, state.priority.with_status(status))
    behind = Status.PRUNED if status is Status.ARMED else status
    solutions = state.outgoing if forward else state.incoming
    for solution in list(solutions):
        nxt = solution.end if forward else solution.start
        if nxt is not None:
            set_status(nxt, forward, behind)
    for copy in list(state.copies):
        set_status(copy, forward, status)
    external = state.external
    if external is not None and not solutions and (status is Status.ENABLED or not state.shielded):
        set_status(external, forward, status)
