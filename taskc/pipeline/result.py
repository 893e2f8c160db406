"""``PlanResult``: the solutions of a planning run as arrays, its statistics and its outcome."""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Literal

import numpy as np
from numpy.typing import NDArray

from taskc.record.solution_model import (
    PlannedSolution,
    SceneChange,
    SceneChangeSegment,
    SolutionDocument,
    Statistics,
    TrajectorySegment,
)

if TYPE_CHECKING:
    from taskc.compiler.build import CompiledTask
    from taskc.pipeline.outputs import SavedOutputs
    from taskc.pipeline.signals import Interrupts
    from taskc.pipeline.task import Task

FloatArray = NDArray[np.float64]
Status = Literal["solved", "failed", "timed out", "interrupted"]
"""How planning ended: solved, failed (the search space is exhausted), timed out, interrupted."""


@dataclass(frozen=True)
class Motion:
    """A timed motion of some joints: the sub-trajectory of one stage.

    Attributes:
        stage: Path of the stage that made it, e.g. ``"pick object/lift object"``.
        cost: The stage's cost of it.
        comment: The stage's comment.
        joint_names: The joints moved, the column order of the arrays.
        t: Seconds from the start of the motion, shape ``(N,)``.
        positions: rad (m for prismatic joints), shape ``(N, len(joint_names))``.
        velocities: rad/s (m/s), same shape.
        accelerations: rad/s² (m/s²), same shape.
    """

    stage: str
    cost: float
    comment: str
    joint_names: tuple[str, ...]
    t: FloatArray
    positions: FloatArray
    velocities: FloatArray
    accelerations: FloatArray

    @property
    def duration_s(self) -> float:
        """Seconds: the time of the last point."""
        return float(self.t[-1])

    @classmethod
    def of(cls, segment: TrajectorySegment) -> Motion:
        """From a solution-file segment (missing derivatives are zeros)."""
        positions = segment.positions()
        velocities = segment.velocities()
        accelerations = segment.accelerations()
        return cls(
            stage=segment.stage,
            cost=float(segment.cost),
            comment=segment.comment,
            joint_names=tuple(segment.joint_names),
            t=segment.times(),
            positions=positions,
            velocities=np.zeros_like(positions) if velocities is None else velocities,
            accelerations=np.zeros_like(positions) if accelerations is None else accelerations,
        )


@dataclass(frozen=True)
class SceneEdit:
    """A stage's edit of the planning scene, taking no time (attach, detach, modify_scene).

    Attributes:
        stage: Path of the stage that made it.
        cost: The stage's cost.
        comment: The stage's comment.
        change: The edit (``change.kind`` is ``"attach"``, ``"detach"``, ...).
    """

    stage: str
    cost: float
    comment: str
    change: SceneChange

    @classmethod
    def of(cls, segment: SceneChangeSegment) -> SceneEdit:
        """From a solution-file segment."""
        return cls(segment.stage, float(segment.cost), segment.comment, segment.scene_change)


Segment = Motion | SceneEdit
"""One step of a solution: a motion or a scene edit."""


@dataclass(frozen=True)
class Solution:
    """One full solution of the task.

    Attributes:
        cost: Its total cost (the ranking key, lowest first).
        duration_s: Seconds: the sum of its motions' durations.
        comment: A note on the whole solution.
        segments: Its motions and scene edits, in execution order.
    """

    cost: float
    duration_s: float
    comment: str
    segments: tuple[Segment, ...]

    @property
    def motions(self) -> tuple[Motion, ...]:
        """Only the motions, in order."""
        return tuple(s for s in self.segments if isinstance(s, Motion))

    @classmethod
    def of(cls, planned: PlannedSolution) -> Solution:
        """From a solution of the solution file."""
        segments = tuple(
            Motion.of(s) if isinstance(s, TrajectorySegment) else SceneEdit.of(s)
            for s in planned.segments
        )
        return cls(float(planned.cost), float(planned.duration_s), planned.comment, segments)


@dataclass
class PlanResult:
    """What :meth:`taskc.Task.plan` found.

    Attributes:
        task: The task planned.
        status: How planning ended.
        solutions: The solutions, cheapest first (at most ``max_solutions``).
        document: The content of ``solution.json`` (``taskc.solution/2``).
        failure: Why nothing was found, as ``taskc plan`` prints it (``""`` when solved).
        seed: The seed planning used.
        signal: The signal that interrupted planning, or None.
        record: Whether :meth:`save` writes the ``plan.rrd`` recording too.
        compiled: The planned stage tree, robot and start scene (for recorders and
            introspection; ``compiled.task`` is the core task).
    """

    task: Task
    status: Status
    solutions: tuple[Solution, ...]
    document: SolutionDocument
    failure: str
    seed: int
    signal: int | None = None
    record: bool = False
    compiled: CompiledTask | None = field(default=None, repr=False)

    @property
    def solved(self) -> bool:
        """Whether at least one solution was found."""
        return bool(self.solutions)

    @property
    def statistics(self) -> Statistics:
        """Planning wall time and per-stage solution and failure counts."""
        assert self.document.statistics is not None  # always written by the pipeline
        return self.document.statistics

    @property
    def planning_time_s(self) -> float:
        """Seconds spent planning."""
        return self.statistics.planning_time_s

    @property
    def found(self) -> int:
        """Solutions found (may exceed ``len(solutions)`` when capped by ``max_solutions``)."""
        return (
            self.compiled.task.num_solutions if self.compiled is not None else len(self.solutions)
        )

    def stage_tree(self) -> str:
        """The per-stage tree ``taskc plan`` prints (solutions, failures, time per stage)."""
        from taskc.record.stage_tree import StageCounts, format_stage_tree

        if self.compiled is not None:
            core = self.compiled.task
            return format_stage_tree(core.statistics(), root_name=core.name)
        rows = [
            StageCounts(s.path, s.solutions, s.failures, s.time_s) for s in self.statistics.stages
        ]
        return format_stage_tree(rows, root_name=self.document.task)

    def summary(self) -> str:
        """The one-line summary ``taskc plan`` prints, e.g. ``3 solutions in 1.20 s (best ...)``."""
        time_s = self.planning_time_s
        if not self.solutions:
            return f"no solution ({self.status}) after {time_s:.2f} s"
        found = self.found
        noun = "solution" if found == 1 else "solutions"
        written = f", {len(self.solutions)} written" if len(self.solutions) < found else ""
        stopped = " before it was interrupted" if self.status == "interrupted" else ""
        best = self.solutions[0].cost
        return f"{found} {noun} in {time_s:.2f} s{stopped} (best cost {best:.4g}{written})"

    def to_json(self) -> str:
        """The text of ``solution.json``."""
        from taskc.record.solution_file import document_to_json

        return document_to_json(self.document)

    def save(
        self,
        out_dir: str | os.PathLike[str],
        *,
        interrupts: Interrupts | None = None,
        relative_to: str | os.PathLike[str] | None = None,
    ) -> SavedOutputs:
        """Write ``solution.json`` (and ``plan.rrd`` when recorded) into ``out_dir``, atomically.

        Each file is written to a temporary file in ``out_dir`` and renamed into
        place (an existing symlink is replaced, never written through); both are
        put in place together, so a new file never sits beside a stale one of the
        other kind. A run interrupted before its first solution writes nothing:
        the previous outputs stay.

        Args:
            out_dir: The output folder (created if missing).
            interrupts: The signal flag of the run (see :class:`taskc.Interrupts`).
            relative_to: The folder the files will be read from, when they are
                moved there after writing (a batch writes into a scratch folder):
                paths in ``solution.json`` are relative to it (default ``out_dir``).

        Returns:
            What was written and notes on what was not.

        Raises:
            TaskError: ``out_dir`` cannot be used or a file cannot be written.
        """
        from taskc.pipeline.outputs import save

        return save(
            self, Path(out_dir), interrupts, None if relative_to is None else Path(relative_to)
        )
