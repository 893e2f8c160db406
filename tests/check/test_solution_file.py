"""The ``taskc.solution/1`` models: round trips, constructors and strict validation."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pytest
import solution_builders as build

from taskc.check import check_document, check_solution_file
from taskc.errors import ConfigError
from taskc.record.solution_file import (
    SceneChange,
    TrajectorySegment,
    parse_solution,
    read_solution_file,
    write_solution_file,
)
from taskc.robot.trajectory import JointTrajectory


def errors(data: Any) -> list[str]:
    with pytest.raises(ConfigError) as info:
        parse_solution(data, "f.json")
    return [f"{d.path}: {d.message}" for d in info.value.diagnostics]


@pytest.fixture(scope="module")
def pick_data(panda) -> dict[str, Any]:
    return build.pick(panda).model_dump(mode="json", exclude_none=True)


def test_a_written_file_reads_back_equal_and_is_written_identically(panda, tmp_path):
    document = build.pick(panda)
    first = write_solution_file(tmp_path / "a.json", document)
    again = read_solution_file(first)
    assert again == document
    second = write_solution_file(tmp_path / "b.json", again)
    assert first.read_bytes() == second.read_bytes()
    assert json.loads(first.read_text())["format"] == "taskc.solution/2"


def test_each_point_is_one_line(panda, tmp_path):
    path = write_solution_file(tmp_path / "s.json", build.simple_move(panda))
    lines = path.read_text().splitlines()
    points = [line for line in lines if line.lstrip().startswith('{"t": ')]
    assert len(points) == len(build.simple_move(panda).solutions[0].segments[0].points)


def test_segments_are_built_from_arrays_and_trajectories():
    times = np.array([0.0, 0.5, 1.0])
    positions = np.array([[0.0, 1.0], [0.5, 1.5], [1.0, 2.0]])
    segment = TrajectorySegment.from_arrays("s", ["a", "b"], times, positions, cost=np.float64(2))
    assert segment.points[1].positions == [0.5, 1.5]
    assert segment.points[1].velocities is None
    assert segment.duration == 1.0 and segment.cost == 2.0
    trajectory = JointTrajectory(("a", "b"), positions, times, np.zeros((3, 2)), np.ones((3, 2)))
    again = TrajectorySegment.from_trajectory("s", trajectory).to_trajectory()
    np.testing.assert_array_equal(again.positions, positions)
    np.testing.assert_array_equal(again.accelerations, np.ones((3, 2)))
    with pytest.raises(ValueError, match="not time-parameterized"):
        TrajectorySegment.from_trajectory("s", JointTrajectory(("a", "b"), positions))


def test_scene_changes_hold_exactly_one_operation():
    assert SceneChange.attaching("o", "l", ["l", "f"]).touch_links == ["f"]
    assert SceneChange.allowing([("o", "l")]).kind == "allow_collisions"
    with pytest.raises(ValueError, match="one operation per scene change, got attach and detach"):
        SceneChange(attach="o", link="l", detach="o")
    with pytest.raises(ValueError, match="attach needs 'link'"):
        SceneChange(attach="o")


def test_malformed_documents_name_every_path(pick_data):
    data = json.loads(json.dumps(pick_data))
    segments = data["solutions"][0]["segments"]
    segments[1]["points"][0]["positions"] = [0.01, 0.02]
    segments[1]["colour"] = "red"
    segments[2] = {"stage": "x"}
    segments[3]["points"][4]["t"] = "0.1"
    segments[5]["scene_change"]["remove_object"] = "table"
    data["seed"] = 1.5
    assert errors(data) == [
        "seed: Input should be a valid integer",
        "solutions[0].segments[1].colour: unknown key (see docs/solution-format.md for the "
        "keys of taskc.solution/2)",
        "solutions[0].segments[2]: a segment needs 'joint_names' and 'points' (a trajectory) "
        "or 'scene_change'",
        "solutions[0].segments[3].points[4].t: Input should be a valid number",
        "solutions[0].segments[5].scene_change: one operation per scene change, got detach "
        "and remove_object",
    ]
    data = json.loads(json.dumps(pick_data))
    data["solutions"][0]["segments"][1]["points"][0]["positions"] = [0.01, 0.02]
    assert errors(data) == ["solutions[0].segments[1].points[0].positions: 2 values for 1 joints"]


def test_joint_names_must_be_the_documents(pick_data):
    data = json.loads(json.dumps(pick_data))
    data["solutions"][0]["segments"][1]["joint_names"] = ["panda_finger_joint2"]
    assert errors(data) == [
        "solutions[0].segments[1].joint_names[0]: joint 'panda_finger_joint2' is not in the "
        "file's joint_names"
    ]
    data = json.loads(json.dumps(pick_data))
    data["start"]["positions"].pop()
    assert errors(data) == ["start.positions: 7 values for 8 joints"]


def test_joint_names_must_match_the_robot(panda):
    data = build.simple_move(panda).model_dump(mode="json", exclude_none=True)
    data["joint_names"][7] = "finger"
    with pytest.raises(ConfigError) as info:
        check_document(parse_solution(data))
    assert str(info.value.diagnostics[0].message) == (
        "joint_names do not match robot 'panda': missing panda_finger_joint1; unknown finger"
    )


def test_the_robot_comes_from_its_config_path_or_the_bundled_name(panda, tmp_path, pick_data):
    data = json.loads(json.dumps(pick_data))
    data["robot"]["config"] = str(panda.config_path)
    path = tmp_path / "with_config.json"
    path.write_text(json.dumps(data))
    report = check_solution_file(path)
    assert report.ok and report.notes == [f"robot config {panda.config_path}"]
    data["robot"]["config"] = "robots/gone.yaml"
    path.write_text(json.dumps(data))
    report = check_solution_file(path)
    assert report.ok
    assert report.notes == [
        f"robot config {tmp_path / 'robots/gone.yaml'} not found; using the bundled 'panda'"
    ]
    data["robot"] = {"name": "robby"}
    path.write_text(json.dumps(data))
    with pytest.raises(ConfigError, match="'robby' is not a bundled robot"):
        check_solution_file(path)


def test_a_file_without_solutions_is_not_valid(pick_data):
    data = json.loads(json.dumps(pick_data))
    data["solutions"] = []
    report = check_document(parse_solution(data))
    assert not report.ok
    assert "no solutions to check" in report.lines()
