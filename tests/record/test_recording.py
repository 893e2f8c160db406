"""A plan recording read back with rerun's own reader holds what a user needs to see."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
from rerun.chunk import RrdReader

from taskc.record.rerun_recorder import record_plan
from taskc.record.rrd_reader import RecordingSummary, read_recording
from taskc.robot import RobotModel

from .conftest import Recorded
from .record_task import FAILURE_COMMENT, IK_FAILURE_COMMENT, build_task


@pytest.fixture(scope="module")
def summary(recorded: Recorded) -> RecordingSummary:
    return read_recording(recorded.path)


def _points(solution: object) -> int:
    total = 0
    for sub in solution.sub_trajectories():  # type: ignore[attr-defined]
        if sub.trajectory is not None:
            total += sub.trajectory.num_points
    return total


def test_robot_link_meshes_are_embedded(summary: RecordingSummary, panda: RobotModel) -> None:
    visual_links = {
        panda.model.frames[g.parentFrame].name for g in panda.visual_model.geometryObjects
    }
    assert len(visual_links) == 11
    assert visual_links <= summary.mesh_links()


def test_one_timeline_per_requested_solution(recorded: Recorded, summary: RecordingSummary) -> None:
    assert len(recorded.task.solutions) == 4
    played = [s.timeline for s in summary.solutions]
    assert played == ["solution_1", "solution_2", "solution_3"]
    assert "solution_4" not in summary.timelines
    for timeline, solution in zip(summary.solutions, recorded.task.solutions, strict=False):
        expected = _points(solution)
        assert expected == 12 + 8
        assert summary.timelines[timeline.timeline] == expected
        assert timeline.frames == expected
        assert timeline.cost == pytest.approx(solution.cost)


def test_solutions_are_in_cost_order(summary: RecordingSummary) -> None:
    costs = [s.cost for s in summary.solutions]
    assert None not in costs
    assert costs == sorted(c for c in costs if c is not None)


def test_every_stage_with_its_counts(recorded: Recorded, summary: RecordingSummary) -> None:
    stats = recorded.task.statistics()
    assert [s.path for s in summary.stages] == [s.path for s in stats]
    for mine, theirs in zip(summary.stages, stats, strict=True):
        assert (mine.num_solutions, mine.num_failures) == (
            theirs.num_solutions,
            theirs.num_failures,
        )
        assert mine.time_s == pytest.approx(theirs.time_s)
        assert mine.kind == theirs.kind
    assert summary.stage("pick object/approach object") is not None
    assert recorded.info.stage_paths == tuple(s.path for s in stats)  # type: ignore[attr-defined]


def test_each_stage_attempt_is_an_entry(recorded: Recorded, summary: RecordingSummary) -> None:
    for stage in recorded.task.stages():
        attempts = summary.attempts.get(stage.relative_path, [])
        assert len(attempts) == stage.num_solutions + len(stage.failures)
        assert sum(a.failed for a in attempts) == len(stage.failures)
        costs = [a.cost for a in attempts if not a.failed]
        assert costs == pytest.approx([s.cost for s in stage.solutions])
    indices = [a.index for group in summary.attempts.values() for a in group]
    assert sorted(indices) == list(range(len(indices)))
    assert summary.timelines["attempt"] == len(indices)


def test_failure_comments_are_text(summary: RecordingSummary) -> None:
    approach = summary.attempts["pick object/approach object"]
    failures = [a for a in approach if a.failed]
    assert [a.comment for a in failures] == [FAILURE_COMMENT]
    assert failures[0].cost is None
    assert any(FAILURE_COMMENT in t for t in summary.texts)
    assert sum(IK_FAILURE_COMMENT in t for t in summary.texts) == 2
    assert "failure 1/1" in failures[0].text


def test_markers_are_drawn_and_unknown_kinds_kept_as_text(summary: RecordingSummary) -> None:
    paths = summary.entity_paths
    assert "/attempt/markers/0_ik_target/axes" in paths
    assert "/attempt/markers/1_contact/bodies" in paths
    assert "/attempt/markers/2_arrow/arrow" in paths
    assert not any("sparkles" in p for p in paths)
    assert any("sparkles 'unknown kind'" in t for t in summary.texts)
    assert any(p.startswith("/ik_ghost/") for p in paths)


def test_arrow_splits_achieved_and_missing(recorded: Recorded) -> None:
    reader = RrdReader(recorded.path)
    for chunk in reader.stream().to_chunks():
        if chunk.entity_path == "/attempt/markers/2_arrow/arrow":
            data = chunk.to_record_batch().to_pydict()
            colors = data["Arrows3D:colors"][0]
            vectors = np.array(data["Arrows3D:vectors"][0])
            break
    else:
        pytest.fail("no arrow marker")
    assert len(colors) == 2  # green achieved part, red missing part
    assert np.linalg.norm(vectors, axis=1) == pytest.approx([0.4 * 0.2, 0.6 * 0.2], abs=1e-6)


def test_attached_object_moves_with_its_link(recorded: Recorded, panda: RobotModel) -> None:
    best = recorded.task.solutions[0]
    last = [s for s in best.sub_trajectories() if s.trajectory is not None][-1]
    assert last.start is not None and last.end is not None
    scene = last.end.scene
    assert "object" in scene.attached
    q_end = np.array(scene.q)
    expected = scene.frame_pose("object", q_end).translation
    hand_start = panda.fk(np.array(last.start.scene.q), "panda_hand").translation
    assert np.linalg.norm(panda.fk(q_end, "panda_hand").translation - hand_start) > 0.01
    reader = RrdReader(recorded.path)
    for chunk in reader.stream().to_chunks():
        if chunk.entity_path == "/scene/poses/object" and "solution_1" in chunk.timeline_names:
            data = chunk.to_record_batch().to_pydict()
            order = np.argsort(data["solution_1"])
            final = np.array(data["Transform3D:translation"][order[-1]][0])
            first = np.array(data["Transform3D:translation"][order[0]][0])
            break
    else:
        pytest.fail("no object poses on solution_1")
    assert final == pytest.approx(expected, abs=1e-5)
    assert np.linalg.norm(final - first) > 0.01


def test_blueprint_and_file_info(recorded: Recorded, summary: RecordingSummary) -> None:
    info = recorded.info
    assert summary.blueprint
    assert summary.application_id == "taskc"
    assert summary.task == "record test"
    assert info.num_bytes == os.path.getsize(recorded.path)  # type: ignore[attr-defined]
    assert info.solution_timelines == ("solution_1", "solution_2", "solution_3")  # type: ignore[attr-defined]
    assert "record test" in summary.tree and "approach object" in summary.tree


def test_failing_task_records_the_failing_stage(
    panda: RobotModel, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    monkeypatch.delenv("AMENT_PREFIX_PATH", raising=False)
    task, scene = build_task(panda, lift=False)
    assert not task.plan()
    info = record_plan(tmp_path / "plan.rrd", robot=panda, start_scene=scene, task=task)
    assert "ROS_PACKAGE_PATH" not in os.environ and "AMENT_PREFIX_PATH" not in os.environ
    assert info.solution_timelines == ()
    summary = read_recording(info.path)
    assert summary.solutions == []
    lift = summary.stage("pick object/lift object")
    assert lift is not None and (lift.num_solutions, lift.num_failures) == (0, 2)
    attempts = summary.attempts["pick object/lift object"]
    assert [a.comment for a in attempts] == [IK_FAILURE_COMMENT] * 2
    assert summary.mesh_links()
