"""Merger: children plan for disjoint joints from the same state; their motions are merged."""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import numpy as np

from taskc.core.context import InitContext
from taskc.core.flags import (
    CONNECT,
    GENERATE,
    PROPAGATE_BACKWARDS,
    PROPAGATE_FORWARDS,
    UNKNOWN,
    InterfaceFlags,
)
from taskc.core.parallel import ParallelContainerBase
from taskc.core.solution import Marker, Solution, SubTrajectory
from taskc.core.stage import Stage
from taskc.core.state import InterfaceState

__all__ = ["MergeError", "MergeFunction", "Merger", "merge_joint_trajectories"]

MergeFunction = Callable[[Sequence[SubTrajectory], bool], tuple[Any, Any]]
"""Merges the children's primitive solutions: ``merge(parts, forward)``.

``forward``: the children started from the same state (else they ended at the
same state, planned backwards). Returns ``(trajectory, scene)``, ``scene`` being
the merged motion's far side: its end scene forward, its start scene backward
(None: the shared state's scene). Raises :class:`MergeError` (or ValueError)
when the parts cannot be merged; the message becomes the failure's comment.
The compiler passes a robot-aware one (``taskc.stages.merge_motions``).
"""


class MergeError(ValueError):
    """Parts that cannot be merged: why, and optionally the rejected motion and markers.

    Args:
        message: Why, e.g. the colliding pair of the merged motion.
        trajectory: The merged motion that was rejected (shown with the failure).
        markers: Markers of the failure (e.g. the colliding pair).
    """

    def __init__(self, message: str, trajectory: Any = None, markers: Sequence[Marker] = ()):
        super().__init__(message)
        self.trajectory = trajectory
        self.markers = list(markers)


def merge_joint_trajectories(
    parts: Sequence[SubTrajectory], forward: bool = True
) -> tuple[Any, Any]:
    """Merge untimed joint trajectories of disjoint joints waypoint by waypoint (robot-free).

    Shorter trajectories hold their last waypoint. The result is untimed and
    unchecked, and the far-side scene is the first part's: only the robot-aware
    merge function the compiler passes combines scenes, re-times and re-checks.

    Raises:
        ValueError: A part has no JointTrajectory, or joints overlap.
    """
    # Imported here: the robot package's __init__ loads pinocchio, which the core
    # must not pull in at import time.
    from taskc.robot.trajectory import JointTrajectory

    trajs: list[JointTrajectory] = []
    for part in parts:
        if not isinstance(part.trajectory, JointTrajectory):
            raise ValueError("only simple, valid joint trajectories can be merged")
        trajs.append(part.trajectory)
    names: list[str] = []
    overlap: list[str] = []
    for traj in trajs:
        for name in traj.joint_names:
            (overlap if name in names else names).append(name)
    if overlap:
        raise ValueError(f"overlapping joints: {', '.join(overlap)}")
    length = max(t.num_points for t in trajs)
    columns = []
    for traj in trajs:
        pad = np.repeat(traj.positions[-1:], length - traj.num_points, axis=0)
        columns.append(np.vstack([traj.positions, pad]))
    merged = JointTrajectory(tuple(names), np.hstack(columns))
    far = parts[0].end if forward else parts[0].start
    return merged, (far.scene if far is not None else None)


class Merger(ParallelContainerBase):
    """Propagating children plan from the same state; every combination is merged.

    Args:
        name: The container's name.
        stages: The children (propagators of one direction).
        merge: Merges the children's primitive solutions (default: the robot-free
            ``merge_joint_trajectories``; compiled tasks get a robot-aware one).
        **kwargs: Passed on to ``Stage``.
    """

    kind = "merger"

    def __init__(
        self,
        name: str,
        stages: Iterable[Stage] = (),
        merge: MergeFunction = merge_joint_trajectories,
        **kwargs: Any,
    ) -> None:
        super().__init__(name, stages, **kwargs)
        self.merge = merge
        self._found: dict[InterfaceState, list[list[SubTrajectory]]] = {}

    def reset(self) -> None:
        """Also forget the collected solutions."""
        super().reset()
        self._found = {}

    def resolve_interface(self, expected: InterfaceFlags, ctx: InitContext) -> None:
        """Resolve like a parallel container; only propagators can be merged."""
        super().resolve_interface(expected, ctx)
        mine = self._required
        if mine == GENERATE:
            ctx.error(self, "a Merger cannot merge generators (yet)")
        elif mine == CONNECT:
            ctx.error(self, "a Merger cannot merge connecting stages; plan them in one Connect")
        elif mine not in (PROPAGATE_FORWARDS, PROPAGATE_BACKWARDS, UNKNOWN):
            ctx.error(self, "a Merger merges only propagating children")

    def compute(self) -> None:
        """Every child that can compute does so once."""
        for child in self._children:
            if child.can_compute():
                child.run_compute()

    def on_child_solution(self, child: Stage, solution: Solution) -> None:
        """Collect; once every child has a solution, merge with all combinations."""
        forward = self._required == PROPAGATE_FORWARDS
        inner = solution.start if forward else solution.end
        external = inner.external if inner is not None else None
        if external is None:
            return
        if not isinstance(solution, SubTrajectory):
            failure = SubTrajectory.failure("only simple, valid trajectories can be merged")
            self._send_merged(external, failure, forward)
            return
        index = self._children.index(child)
        found = self._found.setdefault(external, [[] for _ in self._children])
        others = [found[i] if i != index else [solution] for i in range(len(self._children))]
        found[index].append(solution)
        if any(not part for part in others):
            return
        for combo in itertools.product(*others):
            self._merge(external, list(combo), forward)

    def _merge(self, external: InterfaceState, parts: list[SubTrajectory], forward: bool) -> None:
        markers = [m for p in parts for m in p.markers]
        try:
            trajectory, scene = self.merge(parts, forward)
        except ValueError as exc:
            failure = SubTrajectory.failure(str(exc), getattr(exc, "trajectory", None))
            failure.markers = [*markers, *getattr(exc, "markers", [])]
            self._send_merged(external, failure, forward)
            return
        merged = SubTrajectory(trajectory, sum(p.cost for p in parts), "", markers)
        self._send_merged(external, merged, forward, scene)

    def _send_merged(
        self, external: InterfaceState, solution: SubTrajectory, forward: bool, scene: Any = None
    ) -> None:
        other = InterfaceState(scene if scene is not None else external.scene)
        if forward:
            self.send_forward(external, other, solution)
        else:
            self.send_backward(other, external, solution)
