"""The independent check: replay each solution of a file against its robot and start scene."""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from taskc.check.collisions import MAX_DENSE_STATES, CollisionTracker, TooDense, densify
from taskc.check.motion import (
    Issue,
    JointLimits,
    check_accelerations,
    check_derivatives,
    check_positions,
    check_times,
    check_velocities,
    velocity_jumps,
)
from taskc.check.path_constraints import constraint_issues, constraint_mismatches
from taskc.check.report import CheckReport, Finding, SolutionSummary
from taskc.check.robot_source import load_check_robot
from taskc.check.scene_changes import apply_change
from taskc.check.tolerances import CheckOptions
from taskc.errors import ConfigError, Diagnostic
from taskc.record.solution_file import read_solution_file
from taskc.record.solution_model import (
    PlannedSolution,
    SceneChangeSegment,
    SolutionDocument,
    TrajectorySegment,
)
from taskc.robot.model import RobotModel
from taskc.scene import PlanningScene
from taskc.scene.serialize import scene_from_dict
from taskc.timing.cartesian_speed import link_speeds

if TYPE_CHECKING:
    from taskc.solvers.constraints import PathConstraintSpec

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def _error(file: str, path: str, message: str) -> ConfigError:
    return ConfigError([Diagnostic(file, 0, 0, path, message)])


def _joint_units(robot: RobotModel) -> tuple[str, ...]:
    model = robot.model
    units: list[str] = []
    for j in range(1, model.njoints):
        joint = model.joints[j]
        if joint.nq == 0:
            continue
        short = joint.shortname()
        prismatic = "Prismatic" in short or short in (
            "JointModelPX",
            "JointModelPY",
            "JointModelPZ",
        )
        units.append("m" if prismatic else "rad")
    return tuple(units)


class _Replay:
    """Replays the solutions of one document; shared robot, start scene and limits."""

    def __init__(
        self,
        document: SolutionDocument,
        robot: RobotModel,
        base_dir: Path,
        file: str,
        options: CheckOptions,
        expected: Mapping[str, Sequence[PathConstraintSpec]] | None = None,
    ) -> None:
        self.document = document
        self.expected = expected
        self.robot = robot
        self.base_dir = base_dir
        self.file = file
        self.options = options
        names = robot.joint_names
        index = {n: i for i, n in enumerate(names)}
        missing = [n for n in names if n not in set(document.joint_names)]
        unknown = [n for n in document.joint_names if n not in index]
        if missing or unknown:
            parts = [f"missing {', '.join(missing)}"] if missing else []
            parts += [f"unknown {', '.join(unknown)}"] if unknown else []
            message = f"joint_names do not match robot '{robot.name}': {'; '.join(parts)}"
            raise _error(file, "joint_names", message)
        self.index = index
        order = np.array([index[n] for n in document.joint_names], dtype=int)
        self.order = order
        self.start = np.zeros(len(names))
        self.start[order] = document.start.positions
        units = _joint_units(robot)
        self.limits = JointLimits(
            names,
            robot.lower,
            robot.upper,
            robot.velocity_limits,
            robot.acceleration_limits,
            units,
        )
        self.max_steps = np.array(
            [options.max_step_m if u == "m" else options.max_step_rad for u in units]
        )
        self.scene = scene_from_dict(
            robot, document.scene, self.start, path="scene", base_dir=base_dir, file=file
        )

    def run(self, number: int, solution: PlannedSolution) -> tuple[SolutionSummary, list[Finding]]:
        """Replay one solution: its summary and findings."""
        opts = self.options
        findings: list[Finding] = []

        def add(segment: int | None, stage: str, issues: Iterable[Issue]) -> None:
            ordered = sorted(issues, key=lambda i: -1.0 if i[0] is None else i[0])
            findings.extend(Finding(number, segment, stage, t, k, m) for t, k, m in ordered)

        q = self.start.copy()
        scene = self.scene
        if solution.start is not None:  # the solution's own start state
            q[self.order] = solution.start.positions
            scene = scene.with_state(q)
        if solution.scene is not None:  # the solution's own start scene
            scene = scene_from_dict(
                self.robot,
                solution.scene,
                q,
                path=f"solutions[{number}].scene",
                base_dir=self.base_dir,
                file=self.file,
            )
        velocity: FloatArray | None = np.zeros_like(q)
        tracker = CollisionTracker()
        start_issues = check_positions(np.zeros(1), q[None], self.limits, opts.position_tolerance)
        start_issues = [(None, k, f"start state: {m}") for _, k, m in start_issues]
        start_issues += [
            (None, "collision", f"start state: {m}")
            for _, m in tracker.check(scene, [None], q[None])
        ]
        add(None, "", start_issues)
        moved = False
        motions = changes = waypoints = 0
        for j, segment in enumerate(solution.segments):
            if isinstance(segment, SceneChangeSegment):
                changes += 1
                path = f"solutions[{number}].segments[{j}].scene_change"
                scene, problems = apply_change(
                    scene.with_state(q), segment.scene_change, opts, path, self.base_dir
                )
                issues: list[Issue] = [(None, k, m) for k, m in problems]
                if not _same_edit_continues(solution.segments, j):
                    found = tracker.check(scene, [None], q[None])
                    issues += [(t, "collision", m) for t, m in found]
                add(j, segment.stage, issues)
                continue
            motions += 1
            waypoints += len(segment.points)
            issues, q, velocity = self._motion(segment, q, velocity, moved, scene, tracker)
            moved = True
            scene = scene.with_state(q)
            add(j, segment.stage, issues)
        end: list[Issue] = []
        if velocity is not None:
            texts = velocity_jumps(
                velocity,
                np.zeros_like(velocity),
                self.limits.names,
                self.limits.units,
                opts.velocity_join_tolerance,
                "at the end of the solution (it must end at rest)",
            )
            end += [(None, "continuity", t) for t in texts]
        total = sum(s.duration for s in solution.segments if isinstance(s, TrajectorySegment))
        if abs(total - solution.duration_s) > opts.time_tolerance:
            message = (
                f"duration_s is {solution.duration_s:.6g} s, but the motions last {total:.6g} s"
            )
            end.append((None, "duration", message))
        add(None, "", end)
        summary = SolutionSummary(
            number,
            solution.cost,
            solution.duration_s,
            motions,
            changes,
            waypoints,
            tracker.checked,
            len(findings),
        )
        return summary, findings

    def _motion(
        self,
        segment: TrajectorySegment,
        q: FloatArray,
        velocity: FloatArray | None,
        moved: bool,
        scene: PlanningScene,
        tracker: CollisionTracker,
    ) -> tuple[list[Issue], FloatArray, FloatArray | None]:
        """Check one motion from state ``q``; its issues, end state and end velocity."""
        opts = self.options
        idx = np.array([self.index[n] for n in segment.joint_names], dtype=int)
        limits = self.limits.subset(idx)
        times = segment.times()
        positions = segment.positions()
        velocities = segment.velocities()
        accelerations = segment.accelerations()
        issues = check_times(times, opts.time_tolerance)
        gap = positions[0] - q[idx]
        far = np.flatnonzero(np.abs(gap) > opts.join_tolerance)
        if len(far):
            what = "the end of the previous motion" if moved else "start.positions"
            jumps = ", ".join(
                f"{limits.names[k]} by {gap[k]:+.3g} {limits.units[k]}" for k in far[:3]
            )
            more = f" and {len(far) - 3} more" if len(far) > 3 else ""
            issues.append(
                (
                    0.0,
                    "continuity",
                    f"does not start at {what}: {jumps}{more} (tolerance {opts.join_tolerance:g})",
                )
            )
        issues += check_positions(times, positions, limits, opts.position_tolerance)
        timed = not any(k == "timing" for _, k, _ in issues) and len(times) > 1
        if timed:
            issues += check_velocities(times, positions, velocities, limits, opts.limit_margin)
            issues += check_accelerations(
                times, positions, velocities, accelerations, limits, opts.limit_margin
            )
            issues += check_derivatives(
                times,
                positions,
                velocities,
                accelerations,
                limits,
                opts.limit_margin,
                opts.derivative_rounding,
            )
        end_velocity: FloatArray | None = None
        if velocities is not None:
            entering = np.zeros_like(q)
            entering[idx] = velocities[0]
            if velocity is not None:
                texts = velocity_jumps(
                    velocity,
                    entering,
                    self.limits.names,
                    self.limits.units,
                    opts.velocity_join_tolerance,
                    "at the start of the motion",
                )
                issues += [(0.0, "continuity", t) for t in texts]
            end_velocity = np.zeros_like(q)
            end_velocity[idx] = velocities[-1]
        states = np.repeat(q[None], len(times), axis=0)
        states[:, idx] = positions
        # Each dense state's place along the waypoints (k at waypoint k), then its time.
        waypoints = np.arange(len(times), dtype=float)
        try:
            dense_s, dense_q = densify(waypoints, states, self.max_steps)
        except TooDense as error:
            issues.append(
                (
                    None,
                    "collision",
                    f"not checked for collisions: its waypoints are {error.count:.3g} dense-check "
                    f"steps apart in all (at most {MAX_DENSE_STATES:,}); no real motion moves "
                    "that far",
                )
            )
        else:
            dense_t = np.interp(dense_s, waypoints, times)
            issues += [(t, "collision", m) for t, m in tracker.check(scene, dense_t, dense_q)]
            if segment.path_constraints is not None:
                issues += constraint_issues(
                    segment.path_constraints, scene.with_state(q), idx, dense_s, dense_t, dense_q
                )
        if self.expected is not None:
            issues += self._against_task(segment, scene.with_state(q), idx, states)
        if segment.cartesian_speed_limit is not None and timed:
            issues += self._speed(segment, states, times)
        return issues, states[-1].copy(), end_velocity

    def _against_task(
        self, segment: TrajectorySegment, scene: PlanningScene, idx: IntArray, states: FloatArray
    ) -> list[Issue]:
        """The segment's recorded constraints against those the task gives its stage."""
        assert self.expected is not None
        expected = self.expected.get(segment.stage)
        if expected is None:
            return [(None, "path_constraint", f"the task has no stage '{segment.stage}'")]
        return constraint_mismatches(
            expected, segment.path_constraints, scene, idx, (states[0], states[-1])
        )

    def _speed(
        self, segment: TrajectorySegment, states: FloatArray, times: FloatArray
    ) -> list[Issue]:
        """The stated link speed limit, against the link's speed between waypoints (FK)."""
        limit = segment.cartesian_speed_limit
        assert limit is not None
        if limit.link not in self.robot.frames:
            return [(0.0, "cartesian_speed", f"cartesian_speed_limit: unknown link '{limit.link}'")]
        every = np.arange(states.shape[1])
        speeds = link_speeds(self.robot, states[0], every, states, times, limit.link)
        k = int(np.argmax(speeds))
        allowed = limit.max_speed * (1.0 + self.options.limit_margin)
        if speeds[k] <= allowed:
            return []
        message = (
            f"{limit.link} moves at {speeds[k]:.4g} m/s between waypoints {k} and {k + 1}, "
            f"over its limit {limit.max_speed:g} m/s (+{self.options.limit_margin:.0%})"
        )
        return [(float(times[k]), "cartesian_speed", message)]


def _same_edit_continues(segments: Sequence[object], j: int) -> bool:
    """Whether segment ``j + 1`` is another scene change of segment ``j``'s stage.

    One stage's scene changes (a ``modify_scene`` that adds, attaches and allows)
    are one edit, as a planning-scene diff is in MoveIt: the scene is
    collision-checked after the last of them, not between them.
    """
    if j + 1 >= len(segments):
        return False
    this, following = segments[j], segments[j + 1]
    return (
        isinstance(this, SceneChangeSegment)
        and isinstance(following, SceneChangeSegment)
        and following.stage == this.stage
    )


def check_document(
    document: SolutionDocument,
    *,
    file: str = "",
    base_dir: str | os.PathLike[str] = ".",
    solution: int | None = None,
    options: CheckOptions | None = None,
    robot: str | os.PathLike[str] | None = None,
    expected: Mapping[str, Sequence[PathConstraintSpec]] | None = None,
) -> CheckReport:
    """Replay the solutions of a document against its robot and start scene.

    Checks, for each solution: every motion starts where the previous one ended
    (the first at ``start.positions``); times start at 0 and increase; every
    waypoint is within the position limits; stored and position-implied
    velocities and accelerations are within the limits plus the margin;
    velocities are continuous, from rest to rest; the robot, and the objects it
    holds, are collision-free at every waypoint and at interpolated states in
    between, under the scene changes in file order; the same states keep the
    path constraints their segment records; stated attach and detach poses
    match the replayed ones; ``duration_s`` is the sum of the motions.

    Args:
        document: A validated document.
        file: Its file name, for messages.
        base_dir: Where relative paths in the document resolve (robot config, meshes).
        solution: Check only this solution (its index); all by default.
        options: Tolerances (defaults: :class:`CheckOptions`).
        robot: Check against this robot (a bundled name or a config path)
            instead of the one the document names. Without it, a report
            warning says when the document's robot config differs from the
            bundled robot of its name.
        expected: The path constraints of every stage of the task the file
            claims to solve, by stage path (``taskc check --task``): each
            trajectory segment's records must be its stage's constraints.
            Without it the records are trusted as they are.

    Returns:
        The report: a summary per solution and every finding.

    Raises:
        ConfigError: The document cannot be replayed: unknown robot, joints
            that do not match it, a malformed scene, a solution index out of range.
    """
    opts = options or CheckOptions()
    count = len(document.solutions)
    if solution is not None and not 0 <= solution < count:
        known = f"0 to {count - 1}" if count else "none"
        message = f"solution {solution} does not exist; the file has {count} ({known})"
        raise _error(file, "solutions", message)
    folder = Path(base_dir)
    chosen_robot = robot if robot is None or isinstance(robot, str) else Path(robot)
    model, notes, warnings = load_check_robot(document, folder, file, chosen_robot)
    replay = _Replay(document, model, folder, file, opts, expected)
    report = CheckReport(file, document.task, model.name, notes=notes, warnings=warnings)
    chosen = range(count) if solution is None else [solution]
    out_of_order = _first_out_of_order(document, chosen)
    for i in chosen:
        summary, findings = replay.run(i, document.solutions[i])
        if out_of_order is not None and out_of_order.solution == i:
            findings.insert(0, out_of_order)
            summary = replace(summary, findings=summary.findings + 1)
        report.solutions.append(summary)
        report.findings.extend(findings)
    return report


def _first_out_of_order(document: SolutionDocument, chosen: Iterable[int]) -> Finding | None:
    """The first chosen solution whose cost is below its predecessor's (best first)."""
    costs = [s.cost for s in document.solutions]
    for i in chosen:
        if i > 0 and costs[i] < costs[i - 1]:
            message = (
                f"solutions are not sorted by cost: solution {i} has cost {costs[i]:.6g}, "
                f"lower than solution {i - 1}'s {costs[i - 1]:.6g} (the best must come first)"
            )
            return Finding(i, None, "", None, "order", message)
    return None


def check_solution_file(
    path: str | os.PathLike[str],
    solution: int | None = None,
    options: CheckOptions | None = None,
    robot: str | os.PathLike[str] | None = None,
    expected: Mapping[str, Sequence[PathConstraintSpec]] | None = None,
) -> CheckReport:
    """Read a solution file and check it (:func:`check_document`).

    Raises:
        ConfigError: The file is missing, not JSON, not ``taskc.solution/2``,
            or cannot be replayed; every diagnostic names the JSON path.
    """
    file = os.fspath(path)
    document = read_solution_file(file)
    base_dir = Path(file).resolve().parent
    return check_document(
        document,
        file=file,
        base_dir=base_dir,
        solution=solution,
        options=options,
        robot=robot,
        expected=expected,
    )
