"""``record_plan``: write a planning run to a rerun recording (``plan.rrd``), no viewer needed.

What the file holds (entity paths, timelines) is described in
``docs/introspection.md``; :mod:`taskc.record.rrd_reader` reads it back. This
module imports rerun at the top: import it only on the recording path.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
import pinocchio as pin
import rerun as rr
from numpy.typing import NDArray

from taskc.core.solution import Solution, SubTrajectory
from taskc.errors import TaskcError
from taskc.record.rerun_batch import RowBatcher
from taskc.record.rerun_blueprint import (
    PLOT_ENTITY,
    SEGMENTS_ENTITY,
    STAGES_ENTITY,
    TREE_ENTITY,
    camera_for,
    join_entity_frames,
    plan_blueprint,
)
from taskc.record.rerun_ghost import EefGhost
from taskc.record.rerun_markers import RED, describe, marker_archetypes
from taskc.record.rerun_robot import WORLD_FRAME, RobotTrack
from taskc.record.rerun_scene import ObjectTrack, SceneTrack
from taskc.record.rerun_version import record_versions
from taskc.record.stage_tree import format_stage_tree

if TYPE_CHECKING:
    from taskc.core.report import StageStatistics
    from taskc.core.stage import Stage
    from taskc.robot.model import RobotModel
    from taskc.scene import PlanningScene

FloatArray = NDArray[np.float64]

ATTEMPT_TIMELINE = "attempt"
"""Sequence timeline stepping through every stage's solutions, then its failures."""
ATTEMPT_ENTITY = "attempt/markers"
"""Markers and trail of the attempt at the current ``attempt`` index (cleared at each)."""
APPLICATION_ID = "taskc"
TASK_ENTITY = "task"
END_ENTITY = "task/end"
"""Logged last (static, JSON in ``recording_end``): a recording without it is truncated."""
TRAIL_POINTS = 40
"""About how many tool-frame points an attempt's trail is drawn with (its ends always)."""
IK_TARGET_KINDS = frozenset({"ik_target", "ik", "ik_frame"})
"""Marker kinds that place the end-effector ghost."""
"""The task's name, solution count and planning time (static, JSON in ``task``)."""


class TaskLike(Protocol):
    """What the recorder needs of a planned task (``taskc.core.Task`` provides it)."""

    @property
    def name(self) -> str:
        """The task's name."""
        ...

    @property
    def solutions(self) -> list[Solution]:
        """Full solutions, cheapest first."""
        ...

    def stages(self) -> list[Stage]:
        """Every stage, depth first, root first."""
        ...

    def statistics(self) -> list[StageStatistics]:
        """Per-stage statistics, in the order of ``stages()``."""
        ...


@dataclass(frozen=True)
class RecordingInfo:
    """What ``record_plan`` wrote.

    Attributes:
        path: The ``.rrd`` file.
        num_bytes: Its size.
        seconds: Wall time spent recording.
        solution_timelines: ``solution_1``, ``solution_2``, … in cost order.
        solution_frames: Frames (trajectory points) on each solution timeline.
        num_attempts: Entries on the ``attempt`` timeline.
        stage_paths: Every stage's path below the root (``""`` for the root).
    """

    path: Path
    num_bytes: int
    seconds: float
    solution_timelines: tuple[str, ...]
    solution_frames: tuple[int, ...]
    num_attempts: int
    stage_paths: tuple[str, ...]


def stage_entity(full_path: str) -> str:
    """The entity of a stage: ``task/stages/<root>/<child>/...``, each name escaped."""
    parts = [rr.escape_entity_path_part(p) for p in full_path.split("/")]
    return "/".join([STAGES_ENTITY, *parts])


def _scene_of(state: Any) -> PlanningScene | None:
    scene = getattr(state, "scene", None) if state is not None else None
    if scene is not None and hasattr(scene, "q") and hasattr(scene, "objects"):
        return scene
    return None


def trajectory_states(
    joint_names: Sequence[str], sub: SubTrajectory, base: FloatArray
) -> FloatArray | None:
    """Full robot states along ``sub``'s trajectory, or None if it has no points.

    Args:
        joint_names: The robot's state vector.
        sub: The primitive solution; its trajectory may move only some joints.
        base: The full state the other joints keep.
    """
    traj = sub.trajectory
    positions = getattr(traj, "positions", None)
    if positions is None or len(positions) == 0:
        return None
    states = np.repeat(np.asarray(base, dtype=float)[None, :], len(positions), axis=0)
    for source, name in enumerate(traj.joint_names):
        if name in joint_names:
            states[:, joint_names.index(name)] = positions[:, source]
    return states


class _Frames:
    """Full robot states and their scenes, frame by frame, for one timeline."""

    def __init__(self, scenes: SceneTrack) -> None:
        self.states: list[FloatArray] = []
        self.objects: dict[str, ObjectTrack] = scenes.new_timeline()
        self.scenes = scenes

    def add(self, q: FloatArray, scene: PlanningScene | None) -> None:
        self.states.append(q)
        self.scenes.add_frame(self.objects, scene, q)


class _Recorder:
    """One recording run (state shared by the helper methods)."""

    def __init__(
        self,
        rec: rr.RecordingStream,
        robot: RobotModel,
        start_scene: PlanningScene,
        max_attempts_per_stage: int | None,
    ) -> None:
        self.rec = rec
        self.robot = robot
        self.start_scene = start_scene
        self.names = list(robot.joint_names)
        self.robot_track = RobotTrack(rec, robot)
        self.scenes = SceneTrack(rec)
        self.max_attempts = max_attempts_per_stage
        self.trail_frame = _trail_frame(robot)
        self.world = rr.CoordinateFrame(WORLD_FRAME)
        self.batch = RowBatcher()
        join_entity_frames(rec)
        self.ghost = EefGhost.for_robot(rec, robot, np.array(start_scene.q, dtype=float))

    # ------------------------------------------------------------ solutions
    def solution(self, number: int, solution: Solution) -> int:
        timeline = f"solution_{number}"
        frames = _Frames(self.scenes)
        q = np.array(self.start_scene.q, dtype=float)
        scene: PlanningScene | None = self.start_scene
        notes: list[tuple[int, str]] = []
        for sub in solution.sub_trajectories():
            start_scene = _scene_of(sub.start)
            if start_scene is not None:
                scene = start_scene
                q = np.array(start_scene.q, dtype=float)
            label = sub.creator.relative_path if sub.creator is not None else "?"
            states = trajectory_states(self.names, sub, q)
            what = f"{len(states)} points" if states is not None else "no motion"
            note = f"▶ {label} · cost {sub.cost:.4g} · {what}"
            notes.append((len(frames.states), note + (f": {sub.comment}" if sub.comment else "")))
            if states is not None:
                for row in states:
                    frames.add(row, scene)
                q = states[-1]
            end_scene = _scene_of(sub.end)
            if end_scene is not None:
                scene = end_scene
        if not frames.states:
            frames.add(q, scene)
        n = len(frames.states)
        indices = list(range(n))
        stacked = np.vstack(frames.states)
        self.robot_track.send_states(timeline, indices, stacked)
        self.scenes.send(timeline, indices, frames.objects)
        time_column = rr.TimeColumn(timeline, sequence=indices)
        self.rec.send_columns(PLOT_ENTITY, [time_column], rr.Scalars.columns(scalars=stacked))
        if number == 1:
            names = list(self.robot.joint_names)
            self.rec.log(PLOT_ENTITY, rr.SeriesLines(names=names), static=True)
        at = [min(i, n - 1) for i, _ in notes]
        self.rec.send_columns(
            SEGMENTS_ENTITY,
            [rr.TimeColumn(timeline, sequence=at)],
            rr.TextLog.columns(text=[t for _, t in notes], level=["INFO"] * len(notes)),
        )
        info = {"timeline": timeline, "cost": _finite(solution.cost), "frames": n}
        self.rec.log(
            f"solutions/{timeline}",
            rr.AnyValues(summary=json.dumps(info), comment=solution.comment),
            static=True,
        )
        return n

    # ------------------------------------------------------------- attempts
    def attempts(self, stages: Sequence[Stage], start_index: int = 0) -> int:
        frames = _Frames(self.scenes)
        index = start_index
        indices: list[int] = []
        ghost_poses: list[pin.SE3 | None] = []
        ghost_failed: list[bool] = []
        for stage in stages:
            entries = self._stage_entries(stage)
            texts, levels, at, records = [], [], [], []
            for label, solution in entries:
                q, scene = self._shown_state(solution, index)
                self._markers(solution, q, scene, index)
                pose, failed = self._ik_target(solution, q)
                ghost_poses.append(pose)
                ghost_failed.append(failed)
                frames.add(q, scene)
                indices.append(index)
                texts.append(_attempt_text(stage.relative_path or stage.name, label, solution))
                levels.append("WARN" if solution.is_failure else "INFO")
                at.append(index)
                records.append(_attempt_record(stage.relative_path, label, solution))
                index += 1
            if at:
                self.rec.send_columns(
                    stage_entity(stage.path),
                    [rr.TimeColumn(ATTEMPT_TIMELINE, sequence=at)],
                    [
                        *rr.TextLog.columns(text=texts, level=levels),
                        *rr.AnyValues.columns(attempt_record=records),
                    ],
                )
        if indices:
            # clears first: the markers of the same index are sent after them and win
            self.rec.send_columns(
                ATTEMPT_ENTITY,
                [rr.TimeColumn(ATTEMPT_TIMELINE, sequence=indices)],
                rr.Clear.columns(is_recursive=[True] * len(indices)),
            )
            self.batch.send(self.rec, ATTEMPT_TIMELINE)
            self.robot_track.send_states(ATTEMPT_TIMELINE, indices, np.vstack(frames.states))
            self.scenes.send(ATTEMPT_TIMELINE, indices, frames.objects)
            self.ghost.send(indices, ghost_poses, ghost_failed)
        return index - start_index

    def _ik_target(self, solution: Solution, q: FloatArray) -> tuple[pin.SE3 | None, bool]:
        """Where the end effector was asked to go (first IK-target marker), and if IK failed.

        Where IK succeeded the ghost sits on the reached hand (the state ``q``
        shown), exact even when the marker does not say how its IK frame is
        offset from the link.
        """
        for sub in _with_own(solution):
            for marker in sub.markers:
                if marker.kind.lower().replace(" ", "_") not in IK_TARGET_KINDS:
                    continue
                failed = bool(marker.data.get("failed", solution.is_failure))
                data = _with_ik_offset(marker.data, sub.creator)
                pose = self.ghost.mount_pose(data, None if failed else q)
                if pose is not None:
                    return pose, failed
        return None, False

    def _stage_entries(self, stage: Stage) -> list[tuple[str, Solution]]:
        solutions, failures = stage.solutions, list(stage.failures)
        if self.max_attempts is not None:
            solutions = solutions[: self.max_attempts]
            failures = failures[: self.max_attempts]
        entries = [(f"solution {i}/{stage.num_solutions}", s) for i, s in enumerate(solutions, 1)]
        entries += [(f"failure {i}/{stage.num_failures}", f) for i, f in enumerate(failures, 1)]
        return entries

    def _shown_state(
        self, solution: Solution, index: int
    ) -> tuple[FloatArray, PlanningScene | None]:
        """The robot state an attempt is shown at: where its motion ended, else its end state."""
        scene = _scene_of(solution.end) or _scene_of(solution.start) or self.start_scene
        q = np.array(scene.q, dtype=float)
        trail: list[FloatArray] = []
        for sub in solution.sub_trajectories():
            base = _scene_of(sub.start)
            states = trajectory_states(self.names, sub, base.q if base is not None else q)
            if states is not None:
                trail.extend(states)
        if trail:
            q = trail[-1]
            step = max(1, len(trail) // TRAIL_POINTS)
            picked = [*trail[::step], trail[-1]] if (len(trail) - 1) % step else trail[::step]
            points = [self.robot.fk(s, self.trail_frame).translation for s in picked]
            color = RED if solution.is_failure else (250, 200, 40)
            self.batch.add(
                f"{ATTEMPT_ENTITY}/trail",
                index,
                rr.LineStrips3D([points], colors=[color], radii=0.003, labels=[self.trail_frame]),
                self.world,
            )
        return q, scene

    def _markers(
        self, solution: Solution, q: FloatArray, scene: PlanningScene | None, index: int
    ) -> None:
        markers = [m for sub in _with_own(solution) for m in sub.markers]
        for j, marker in enumerate(markers):
            state = marker.data.get("state")
            at = q
            if state is not None and np.size(state) == len(q):
                at = np.asarray(state, dtype=float)

            def position(body: str, at: FloatArray = at) -> FloatArray | None:
                return _body_position(self.robot, scene, body, at)

            for sub_entity, archetype in marker_archetypes(marker, position):
                kind = rr.escape_entity_path_part(f"{j}_{marker.kind}")
                entity = f"{ATTEMPT_ENTITY}/{kind}/{sub_entity}"
                self.batch.add(entity, index, archetype, self.world)

    # ---------------------------------------------------------------- tree
    def tree(self, task: TaskLike, seconds: float | None) -> None:
        stats = task.statistics()
        text = format_stage_tree(stats, root_name=task.name)
        header = f"# {task.name}\n\n{len(task.solutions)} solution(s)"
        if seconds is not None:
            header += f", planned in {seconds:.3f} s"
        self.rec.log(
            TREE_ENTITY,
            rr.TextDocument(f"{header}\n\n```text\n{text}\n```\n", media_type="text/markdown"),
            static=True,
        )
        summary = {"name": task.name, "solutions": len(task.solutions), "planning_time_s": seconds}
        self.rec.log(TASK_ENTITY, rr.AnyValues(task=json.dumps(summary)), static=True)
        for order, s in enumerate(stats):
            self.rec.log(
                stage_entity(s.full_path),
                rr.AnyValues(
                    stage=json.dumps(
                        {
                            "order": order,
                            "path": s.path,
                            "name": s.name,
                            "kind": s.kind,
                            "depth": s.depth,
                            "solutions": s.num_solutions,
                            "failures": s.num_failures,
                            "time_s": s.time_s,
                            "computes": s.num_computes,
                        }
                    )
                ),
                static=True,
            )


def _with_own(solution: Solution) -> Iterable[Solution]:
    """The solution itself (its own markers) and, below it, its primitive solutions."""
    yield solution
    for sub in solution.sub_trajectories():
        if sub is not solution:
            yield sub


def _attempt_text(path: str, label: str, solution: Solution) -> str:
    mark = "✗" if solution.is_failure else "✓"
    cost = "inf" if solution.is_failure else f"{solution.cost:.4g}"
    text = f"{mark} {path} · {label} · cost {cost}"
    if solution.comment:
        text += f": {solution.comment}"
    markers = [describe(m) for m in solution.markers]
    if markers:
        text += " [" + "; ".join(markers) + "]"
    return text


def _with_ik_offset(data: dict[str, Any], creator: Stage | None) -> dict[str, Any]:
    """The marker's data, with the creating stage's IK-frame offset if the marker lacks one."""
    if "offset" in data or creator is None:
        return data
    try:
        ik = creator.properties.get("ik_frame", None)
    except (KeyError, TypeError):
        return data
    link, offset = getattr(ik, "link", None), getattr(ik, "offset", None)
    if offset is None or (data.get("link") not in (None, link)):
        return data
    return {**data, "offset": offset, "link": link}


def _attempt_record(path: str, label: str, solution: Solution) -> str:
    return json.dumps(
        {
            "stage": path,
            "label": label,
            "failed": solution.is_failure,
            "cost": _finite(solution.cost),
            "comment": solution.comment,
            "markers": [{"kind": m.kind, "name": m.name} for m in solution.markers],
        }
    )


def _trail_frame(robot: RobotModel) -> str:
    if robot.tool_frames:
        return next(iter(robot.tool_frames))
    for eef in robot.end_effectors.values():
        return eef.parent_link
    return robot.links[-1]


def _body_position(
    robot: RobotModel, scene: PlanningScene | None, body: str, q: FloatArray
) -> FloatArray | None:
    try:
        if body in robot.frames:
            return np.asarray(robot.fk(q, body).translation, dtype=float)
        if scene is not None and scene.has_frame(body):
            return np.asarray(scene.frame_pose(body, q).translation, dtype=float)
    except (TaskcError, ValueError):
        return None
    return None


def _camera(scene: PlanningScene) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
    """A 3D-view camera that frames the robot's base, its reach upwards and the objects."""
    points = [(0.0, 0.0, 0.0), (0.0, 0.0, 0.9)]
    points += [tuple(o.pose.translation) for o in scene.objects.values()]
    return camera_for(points)


def _finite(value: float) -> float | None:
    return value if math.isfinite(value) else None


def record_plan(
    path: str | Path,
    *,
    robot: RobotModel,
    start_scene: PlanningScene,
    task: TaskLike,
    max_solutions_to_play: int | None = None,
    max_attempts_per_stage: int | None = 200,
    planning_time_s: float | None = None,
) -> RecordingInfo:
    """Write the robot, the scene, the solutions and every stage's attempts to ``path``.

    Args:
        path: The ``.rrd`` file to write (replaced if it exists).
        robot: The robot (its URDF meshes are embedded once).
        start_scene: The scene planning started from (objects, start state).
        task: The planned task (``taskc.core.Task`` or anything ``TaskLike``).
        max_solutions_to_play: How many of the best solutions get a timeline
            (None: all).
        max_attempts_per_stage: Cap on the solutions and on the failures recorded
            per stage on the ``attempt`` timeline (None: no cap); counts are
            always complete.
        planning_time_s: Shown in the stage tree's header; default the task's
            ``planning_time`` if it has one.

    Returns:
        What was written.
    """
    t0 = time.perf_counter()
    target = Path(path)
    solutions = list(task.solutions)
    if max_solutions_to_play is not None:
        solutions = solutions[: max(0, max_solutions_to_play)]
    timeline = "solution_1" if solutions else ATTEMPT_TIMELINE
    rec = rr.RecordingStream(APPLICATION_ID, recording_id=f"{task.name}-{time.time_ns()}")
    rec.set_log_time_enabled(False)
    rec.set_log_tick_enabled(False)
    rec.save(
        target,
        default_blueprint=plan_blueprint(timeline, robot.urdf_info.name, _camera(start_scene)),
    )
    try:
        record_versions(rec)
        recorder = _Recorder(rec, robot, start_scene, max_attempts_per_stage)
        if planning_time_s is None:
            planning_time_s = getattr(task, "planning_time", None)
        recorder.tree(task, planning_time_s)
        frames = tuple(recorder.solution(i, s) for i, s in enumerate(solutions, 1))
        stages = task.stages()
        num_attempts = recorder.attempts(stages)
        rec.flush()
        # Written after everything else is in the file: without it, the file was cut short.
        end = json.dumps({"solutions": len(solutions), "attempts": num_attempts})
        rec.log(END_ENTITY, rr.AnyValues(recording_end=end), static=True)
        rec.flush()
    finally:
        rec.disconnect()
    return RecordingInfo(
        path=target,
        num_bytes=target.stat().st_size,
        seconds=time.perf_counter() - t0,
        solution_timelines=tuple(f"solution_{i}" for i in range(1, len(solutions) + 1)),
        solution_frames=frames,
        num_attempts=num_attempts,
        stage_paths=tuple(s.relative_path for s in stages),
    )
