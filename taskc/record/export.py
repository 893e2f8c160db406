"""``export_solutions``: a planned task as a ``taskc.solution/2`` document (the solution file).

Each full solution is flattened into its primitive sub-solutions in time order
(``Solution.sub_trajectories``). A sub-solution with a trajectory becomes a
trajectory segment; what changed in the scene between its start and end state
(objects, attachments, allowed collisions) becomes scene-change segments after
it, found by diffing the two :class:`~taskc.scene.PlanningScene` snapshots
(:mod:`taskc.record.scene_diff`). A sub-solution's motion was planned in its
start scene, so its scene changes take effect once it has ended.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from taskc.errors import TaskcError
from taskc.record.scene_diff import scene_changes
from taskc.record.solution_model import (
    PlannedSolution,
    RobotReference,
    SceneChange,
    SceneChangeSegment,
    SolutionDocument,
    StageStatistics,
    StartState,
    Statistics,
    TrajectorySegment,
)
from taskc.robot.trajectory import JointTrajectory
from taskc.scene import PlanningScene
from taskc.scene.serialize import scene_to_dict

if TYPE_CHECKING:
    from taskc.core.report import StageStatistics as CoreStageStatistics
    from taskc.core.solution import Solution, SubTrajectory
    from taskc.robot.model import RobotModel

__all__ = [
    "ExportableTask",
    "export_solutions",
    "export_statistics",
    "robot_reference",
    "solution_scene",
    "solution_segments",
    "stage_label",
    "trajectory_segment",
]

Segment = TrajectorySegment | SceneChangeSegment


class ExportableTask(Protocol):
    """What the exporter needs of a planned task (``taskc.core.Task`` has it)."""

    @property
    def name(self) -> str:
        """The task's name."""
        ...

    @property
    def solutions(self) -> list[Solution]:
        """Full solutions, cheapest first."""
        ...

    def statistics(self) -> list[CoreStageStatistics]:
        """Per-stage statistics, depth first, the root first."""
        ...


def stage_label(sub: SubTrajectory, root_name: str) -> str:
    """The path of the stage that made ``sub``, below the task root (``pick/lift``).

    The root itself (which never makes primitive solutions) is called ``root_name``.
    """
    creator = sub.creator
    if creator is None:
        return root_name or "?"
    return creator.relative_path or creator.name or root_name or "?"


def _timed(trajectory: JointTrajectory, robot: RobotModel, stage: str) -> JointTrajectory:
    """``trajectory`` with times starting at 0; an untimed path is timed with TOPPRA."""
    if trajectory.times is not None:
        times = np.asarray(trajectory.times, dtype=float)
        if len(times) and times[0] != 0.0:
            times = times - times[0]
        return replace(trajectory, times=times)
    if trajectory.num_points == 1:
        return replace(trajectory, times=np.zeros(1))
    from taskc.timing import time_parameterize

    idx = [robot.joint_index(name) for name in trajectory.joint_names]
    velocity = np.asarray(robot.velocity_limits, dtype=float)[idx]
    acceleration = np.asarray(robot.acceleration_limits, dtype=float)[idx]
    timing = time_parameterize(trajectory, velocity, acceleration)
    if not timing.success:
        raise TaskcError(
            f"stage '{stage}': its trajectory has no times and cannot be timed: {timing.comment}"
        )
    return replace(timing.trajectory, path_constraints=trajectory.path_constraints)


def trajectory_segment(
    stage: str,
    trajectory: object,
    robot: RobotModel,
    *,
    cost: float = 0.0,
    comment: str = "",
) -> TrajectorySegment | None:
    """A trajectory segment over the trajectory's own joints, or None without motion data.

    ``trajectory`` is a sub-solution's payload: anything but a non-empty
    :class:`~taskc.robot.trajectory.JointTrajectory` gives None.

    Columns of joints that are not state variables of ``robot`` (mimic joints)
    are dropped; a trajectory without points or without any robot joint gives
    None.

    Raises:
        TaskcError: The trajectory is untimed and TOPPRA cannot time it.
    """
    if not isinstance(trajectory, JointTrajectory) or trajectory.num_points == 0:
        return None  # no motion: a generator, a scene edit, or a mockup's opaque payload
    known = set(robot.joint_names)
    keep = [i for i, name in enumerate(trajectory.joint_names) if name in known]
    if not keep:
        return None
    if len(keep) < len(trajectory.joint_names):
        trajectory = _columns(trajectory, keep)
    timed = _timed(trajectory, robot, stage)
    return TrajectorySegment.from_trajectory(stage, timed, cost=cost, comment=comment)


def _columns(trajectory: JointTrajectory, keep: Sequence[int]) -> JointTrajectory:
    def pick(values: np.ndarray | None) -> np.ndarray | None:
        return None if values is None else np.asarray(values)[:, list(keep)]

    return JointTrajectory(
        tuple(trajectory.joint_names[i] for i in keep),
        trajectory.positions[:, list(keep)],
        trajectory.times,
        pick(trajectory.velocities),
        pick(trajectory.accelerations),
        trajectory.speed_limit,
        trajectory.path_constraints,
    )


def _scene(state: object) -> PlanningScene | None:
    scene = getattr(state, "scene", None)
    return scene if isinstance(scene, PlanningScene) else None


class SegmentCache:
    """What full solutions that share sub-solutions share, made once per export.

    The motion segment of each sub-solution and the scene changes between two
    scenes. Entries hold their keys' objects, so an id is not reused meanwhile.
    """

    def __init__(self) -> None:
        self._motions: dict[int, tuple[object, TrajectorySegment | None]] = {}
        self._changes: dict[tuple[int, int], tuple[object, object, list[SceneChange]]] = {}

    def motion(self, sub: Any, stage: str, robot: RobotModel) -> TrajectorySegment | None:
        """``trajectory_segment`` of the sub-solution ``sub``."""
        found = self._motions.get(id(sub))
        if found is None:
            made = trajectory_segment(
                stage, sub.trajectory, robot, cost=sub.cost, comment=sub.comment
            )
            found = self._motions[id(sub)] = (sub, made)
        return found[1]

    def changes(self, before: PlanningScene, after: PlanningScene) -> list[SceneChange]:
        """``scene_changes(before, after)``."""
        key = (id(before), id(after))
        found = self._changes.get(key)
        if found is None:
            found = self._changes[key] = (before, after, scene_changes(before, after))
        return found[2]


def solution_segments(
    solution: Solution,
    robot: RobotModel,
    start_scene: PlanningScene,
    root_name: str = "task",
    cache: SegmentCache | None = None,
) -> list[Segment]:
    """One full solution as segments in execution order.

    For each primitive sub-solution: scene changes from the scene the previous
    one ended in to this one's start scene (normally none), its trajectory, then
    the scene changes from its start to its end scene. The sub-solution's cost
    and comment go on its trajectory segment, or on its first scene change when
    it has no motion; sub-solutions with neither (generators) leave no segment.

    Args:
        solution: A full solution of the task.
        robot: The robot (which joints are state variables; limits for timing).
        start_scene: The scene planning started from.
        root_name: The task's name, for a stage without a path.
        cache: Shared with the other solutions of the same task (None: a new one).

    Raises:
        TaskcError: A trajectory is untimed and cannot be timed.
    """
    cache = SegmentCache() if cache is None else cache
    segments: list[Segment] = []
    current = start_scene
    for sub in solution.sub_trajectories():
        stage = stage_label(sub, root_name)
        begin = _scene(sub.start) or current
        end = _scene(sub.end) or begin
        pending = [(stage, c) for c in cache.changes(current, begin)]
        motion = cache.motion(sub, stage, robot)
        changes = cache.changes(begin, end)
        segments.extend(SceneChangeSegment(stage=s, scene_change=c) for s, c in pending)
        if motion is not None:
            segments.append(motion)
        for i, change in enumerate(changes):
            own = motion is None and i == 0
            segments.append(
                SceneChangeSegment(
                    stage=stage,
                    cost=float(sub.cost) if own else 0.0,
                    comment=sub.comment if own else "",
                    scene_change=change,
                )
            )
        current = end
    return segments


def solution_start(solution: Solution, start_scene: PlanningScene) -> StartState | None:
    """The state ``solution`` starts from, if it is not the start scene's (else None).

    A task whose first stage is a ``fixed_state`` (or alternatives of them), or whose
    only stage is an IK generator, has solutions that start elsewhere than the task's
    start state; the file records each one's own start so that it can be replayed.
    """
    first = next(iter(solution.sub_trajectories()), None)
    scene = _scene(first.start) if first is not None else None
    if scene is None:
        return None
    q = np.asarray(scene.q, dtype=float)
    if q.shape == np.shape(start_scene.q) and np.array_equal(q, start_scene.q):
        return None
    return StartState.from_array(q)


def solution_scene(solution: Solution, start_scene: PlanningScene) -> PlanningScene | None:
    """The scene ``solution`` starts in, if its objects or collisions are not the start scene's.

    A task planned backward from its current state through a scene change (an
    object added backward: MTC's ``test_bw_add_object``) starts in a scene
    without that object; MTC's solution has that scene as its start scene, and
    so does the file (else None: the file's scene).
    """
    first = next(iter(solution.sub_trajectories()), None)
    scene = _scene(first.start) if first is not None else None
    if scene is None or not scene_changes(start_scene.with_state(scene.q), scene):
        return None
    return scene


def export_statistics(task: ExportableTask, planning_time_s: float) -> Statistics:
    """The run's statistics: planning wall time and per-stage counts (root path ``""``)."""
    stages = [
        StageStatistics(
            path=s.path,
            solutions=int(s.num_solutions),
            failures=int(s.num_failures),
            time_s=max(0.0, float(s.time_s)),
        )
        for s in task.statistics()
    ]
    return Statistics(planning_time_s=max(0.0, float(planning_time_s)), stages=stages)


def export_solutions(
    task: ExportableTask,
    robot: RobotModel,
    start_scene: PlanningScene,
    *,
    task_name: str,
    seed: int | None,
    robot_ref: RobotReference,
    max_solutions: int | None = None,
    planning_time_s: float,
) -> SolutionDocument:
    """The solution document of a planned task: best solution first.

    Same planning run, same document: every field but the statistics' times
    depends only on the solutions, and the solution file is written with a
    fixed key order and full-precision numbers.

    Args:
        task: The planned task.
        robot: Its robot.
        start_scene: The scene planning started from (written as ``scene`` and
            ``start``).
        task_name: The name written as ``task``.
        seed: The planning seed.
        robot_ref: How a reader finds the robot (:func:`robot_reference`).
        max_solutions: Write at most this many solutions (None: all).
        planning_time_s: Wall time of planning.

    Returns:
        The document (write it with ``write_solution_file``).

    Raises:
        TaskcError: A trajectory is untimed and cannot be timed.
    """
    solutions = list(task.solutions)
    if max_solutions is not None:
        solutions = solutions[: max(0, max_solutions)]
    cache = SegmentCache()
    planned = [_planned(s, robot, start_scene, task_name, cache) for s in solutions]
    return SolutionDocument(
        task=task_name,
        seed=seed,
        robot=robot_ref,
        joint_names=list(robot.joint_names),
        scene=scene_to_dict(start_scene),
        start=StartState.from_array(start_scene.q),
        solutions=planned,
        statistics=export_statistics(task, planning_time_s),
    )


def _planned(
    solution: Solution,
    robot: RobotModel,
    start_scene: PlanningScene,
    task_name: str,
    cache: SegmentCache,
) -> PlannedSolution:
    own_scene = solution_scene(solution, start_scene)
    begin = start_scene if own_scene is None else own_scene
    return PlannedSolution.from_segments(
        solution_segments(solution, robot, begin, task_name, cache),
        cost=float(solution.cost),
        comment=solution.comment,
        start=solution_start(solution, start_scene),
        scene=None if own_scene is None else scene_to_dict(own_scene),
    )


def robot_reference(robot: RobotModel, out_dir: str | os.PathLike[str]) -> RobotReference:
    """How a solution file in ``out_dir`` names ``robot``.

    A bundled robot is named only (plus its URDF and SRDF, informational); a
    robot from another config file also gets ``config``, relative to
    ``out_dir`` where possible.
    """
    from taskc.robot import resources

    urdf = str(robot.origin.given_urdf or robot.urdf_path)
    srdf = str(robot.srdf_path) if robot.srdf_path else None
    if robot.origin.inline is not None:
        return RobotReference(name=robot.name, urdf=urdf, srdf=srdf, sources=robot.origin.inline)
    config = Path(robot.config_path).resolve()
    bundled = resources.bundled_dir().resolve()
    if config.parent == bundled:
        return RobotReference(name=robot.name, urdf=urdf, srdf=srdf)
    try:
        where = os.path.relpath(config, Path(out_dir).resolve())
    except ValueError:  # another drive
        where = str(config)
    return RobotReference(name=robot.name, config=where, urdf=urdf, srdf=srdf)
