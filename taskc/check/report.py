"""What an independent check of a solution file found: findings, summaries, the report."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

FindingKind = Literal[
    "continuity",
    "timing",
    "position_limit",
    "velocity_limit",
    "acceleration_limit",
    "cartesian_speed",
    "path_constraint",
    "derivatives",
    "collision",
    "scene_change",
    "attached_object",
    "duration",
    "order",
]
"""What a finding is about."""


@dataclass(frozen=True)
class Finding:
    """One way a solution breaks physics, limits or its own file.

    Attributes:
        solution: Index of the solution in the file (0 = best).
        segment: Index of the segment in the solution; None for the solution as
            a whole (its start state, its end, its duration).
        stage: The segment's stage path ('' when ``segment`` is None).
        time: Seconds from the segment's start (the file's ``t``), or None.
        kind: The category.
        message: What is wrong, with the numbers and the limit or tolerance.
    """

    solution: int
    segment: int | None
    stage: str
    time: float | None
    kind: FindingKind
    message: str

    @property
    def where(self) -> str:
        """``solution 1, segment 4 'pick object/lift object' t=0.42s``."""
        text = f"solution {self.solution}"
        if self.segment is not None:
            text += f", segment {self.segment} '{self.stage}'"
        if self.time is not None:
            seconds = f"{self.time:.3f}".rstrip("0").rstrip(".")
            text += f" t={seconds}s"
        return text

    def __str__(self) -> str:
        return f"{self.where}: {self.message}"


@dataclass(frozen=True)
class SolutionSummary:
    """Counts of one replayed solution.

    Attributes:
        index: Index in the file.
        cost: The cost the file gives.
        duration_s: The duration the file gives.
        trajectory_segments: Segments with motion.
        scene_changes: Segments that edit the scene.
        waypoints: Waypoints checked.
        collision_checks: Robot states checked for collisions (waypoints and
            the states interpolated between them).
        findings: Number of findings.
    """

    index: int
    cost: float
    duration_s: float
    trajectory_segments: int
    scene_changes: int
    waypoints: int
    collision_checks: int
    findings: int

    @property
    def ok(self) -> bool:
        """Whether nothing was found."""
        return self.findings == 0

    def __str__(self) -> str:
        verdict = "ok" if self.ok else f"{self.findings} finding(s)"
        return (
            f"solution {self.index}: cost {self.cost:.4g}, {self.duration_s:.3f} s, "
            f"{self.trajectory_segments} motions, {self.scene_changes} scene changes, "
            f"{self.collision_checks} states checked: {verdict}"
        )


@dataclass
class CheckReport:
    """The result of checking a solution file.

    Attributes:
        file: The file checked ('' for an in-memory document).
        task: The task's name.
        robot: The robot's name.
        solutions: One summary per checked solution.
        findings: Every finding, by solution, then segment, then time.
        notes: Remarks that are not findings (e.g. which robot config was used).
        warnings: Reasons to distrust the result that are not findings (e.g.
            the file's robot config differs from the bundled robot).
    """

    file: str
    task: str
    robot: str
    solutions: list[SolutionSummary] = field(default_factory=list)
    findings: list[Finding] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        """Whether at least one solution was checked and nothing was found."""
        return bool(self.solutions) and not self.findings

    @property
    def valid(self) -> bool:
        """Same as :attr:`ok`: the name of the public API (``taskc.check(...).valid``)."""
        return self.ok

    def findings_of(self, solution: int) -> list[Finding]:
        """The findings of one solution."""
        return [f for f in self.findings if f.solution == solution]

    def lines(self) -> list[str]:
        """The report as text lines: a summary per solution, each followed by its findings."""
        out = [f"{self.file or '<document>'}: task '{self.task}' on robot '{self.robot}'"]
        out += [f"note: {note}" for note in self.notes]
        out += [f"warning: {warning}" for warning in self.warnings]
        if not self.solutions:
            out.append("no solutions to check")
        for summary in self.solutions:
            out.append(str(summary))
            out += [f"  {finding}" for finding in self.findings_of(summary.index)]
        valid = sum(s.ok for s in self.solutions)
        out.append(f"{valid} of {len(self.solutions)} solution(s) valid")
        return out
