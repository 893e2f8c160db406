"""Solutions: primitive sub-trajectories, serial sequences and wrapped (lifted) solutions."""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from taskc.core.stage import Stage
    from taskc.core.state import InterfaceState

__all__ = ["Marker", "Solution", "SolutionSequence", "SubTrajectory", "WrappedSolution"]

INF = math.inf


@dataclass(frozen=True)
class Marker:
    """A visual hint attached to a solution (grasp frame, approach arrow, colliding pair).

    Attributes:
        kind: What it depicts, e.g. ``"frame"``, ``"arrow"``, ``"contact"``.
        name: A label, e.g. ``"target frame"``.
        data: The payload (poses, points, link names), interpreted by the recorder.
    """

    kind: str
    name: str
    data: dict[str, Any] = field(default_factory=dict)


class Solution:
    """Base of all solutions: cost, comment, markers, creator stage, start and end state.

    A failure is a solution of infinite cost; its comment says why.
    """

    __slots__ = ("comment", "cost", "creator", "end", "markers", "start")

    def __init__(self, cost: float = 0.0, comment: str = "", markers: list[Marker] | None = None):
        self.cost: float = float(cost)
        self.comment: str = comment
        self.markers: list[Marker] = list(markers) if markers else []
        self.creator: Stage | None = None
        self.start: InterfaceState | None = None
        self.end: InterfaceState | None = None

    def __repr__(self) -> str:
        who = self.creator.name if self.creator is not None else "?"
        note = f", {self.comment!r}" if self.comment else ""
        return f"{type(self).__name__}({who}, cost={self.cost:g}{note})"

    @property
    def is_failure(self) -> bool:
        """Whether the cost is infinite (or NaN)."""
        return not math.isfinite(self.cost)

    def mark_as_failure(self, message: str = "") -> None:
        """Set the cost to infinity and prepend ``message`` to the comment."""
        self.cost = INF
        if message:
            self.comment = f"{message}, {self.comment}" if self.comment else message

    def add_comment(self, text: str) -> None:
        """Append ``text`` to the comment: ``"orig (text)"``, or ``text`` if empty."""
        if not text:
            return
        self.comment = f"{self.comment} ({text})" if self.comment else text

    def sub_trajectories(self) -> Iterator[SubTrajectory]:
        """The primitive solutions this solution is made of, in temporal order."""
        raise NotImplementedError

    def children(self) -> list[Solution]:
        """Direct sub-solutions (empty for primitive ones)."""
        return []


class SubTrajectory(Solution):
    """A primitive solution: an optional trajectory between two states.

    Args:
        trajectory: Opaque to the core; typically ``taskc.robot.trajectory.JointTrajectory``
            or None (e.g. a generator or a scene change).
        cost: The stage's own cost (a cost term may replace it).
        comment: Free text (a failure's reason).
        markers: Visual hints.
    """

    __slots__ = ("trajectory",)

    def __init__(
        self,
        trajectory: Any = None,
        cost: float = 0.0,
        comment: str = "",
        markers: list[Marker] | None = None,
    ) -> None:
        super().__init__(cost, comment, markers)
        self.trajectory: Any = trajectory

    @classmethod
    def failure(cls, message: str, trajectory: Any = None) -> SubTrajectory:
        """A failed sub-trajectory with ``message`` as its comment."""
        return cls(trajectory, INF, message)

    def sub_trajectories(self) -> Iterator[SubTrajectory]:
        """Itself."""
        yield self


class SolutionSequence(Solution):
    """The solutions of a serial container's children, start to end; cost = their sum."""

    __slots__ = ("solutions",)

    def __init__(self, solutions: list[Solution], cost: float | None = None) -> None:
        super().__init__(sum(s.cost for s in solutions) if cost is None else cost)
        self.solutions: list[Solution] = solutions

    def sub_trajectories(self) -> Iterator[SubTrajectory]:
        """All primitive solutions, in temporal order."""
        for s in self.solutions:
            yield from s.sub_trajectories()

    def children(self) -> list[Solution]:
        """The children's solutions, in order."""
        return list(self.solutions)


class WrappedSolution(Solution):
    """A child's solution lifted by a parallel container or wrapper.

    Cost and comment default to the wrapped solution's but may differ (cost transforms,
    filters); the wrapped solution itself is never changed.
    """

    __slots__ = ("wrapped",)

    def __init__(
        self, wrapped: Solution, cost: float | None = None, comment: str | None = None
    ) -> None:
        super().__init__(
            wrapped.cost if cost is None else cost,
            wrapped.comment if comment is None else comment,
        )
        self.wrapped: Solution = wrapped

    def sub_trajectories(self) -> Iterator[SubTrajectory]:
        """The wrapped solution's primitive solutions."""
        return self.wrapped.sub_trajectories()

    def children(self) -> list[Solution]:
        """The wrapped solution."""
        return [self.wrapped]
