"""``taskc check`` does not trust the file: the robot it names, derivatives, cost order."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
import solution_builders as build
import yaml
from typer.testing import CliRunner

from taskc.check import CheckReport, check_document, check_solution_file
from taskc.cli.app import app
from taskc.record.solution_file import parse_solution, write_solution_file
from taskc.robot import RobotModel

runner = CliRunner()

ALL_JOINTS = (*build.ARM, build.FINGER)


def doctored_config(panda: RobotModel, folder: Path) -> Path:
    """A copy of the bundled Panda config that raises every limit to 1e9."""
    config = yaml.safe_load(panda.config_path.read_text(encoding="utf-8"))
    config["acceleration_limits"] = dict.fromkeys(ALL_JOINTS, 1.0e9)
    config["velocity_limits"] = dict.fromkeys(ALL_JOINTS, 1.0e9)
    path = folder / "robot.yaml"
    path.write_text(yaml.safe_dump(config), encoding="utf-8")
    return path


def ten_times_faster(panda: RobotModel) -> dict[str, Any]:
    """The simple move, 10× faster than the Panda can go (its limits are at 50 %)."""
    data = build.simple_move(panda).model_dump(mode="json", exclude_none=True)
    solution = data["solutions"][0]
    for point in solution["segments"][0]["points"]:
        point["t"] /= 10.0
        point["velocities"] = [v * 10.0 for v in point["velocities"]]
        point["accelerations"] = [a * 100.0 for a in point["accelerations"]]
    solution["duration_s"] = solution["segments"][0]["points"][-1]["t"]
    return data


@pytest.fixture
def doctored_file(panda, tmp_path) -> Path:
    config = doctored_config(panda, tmp_path)
    data = ten_times_faster(panda)
    data["robot"]["config"] = config.name
    path = tmp_path / "solution.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def kinds(report: CheckReport) -> set[str]:
    return {f.kind for f in report.findings}


def test_a_doctored_robot_config_is_warned_about(doctored_file):
    report = check_solution_file(doctored_file)
    assert report.ok  # within the doctored limits
    assert len(report.warnings) == 1
    warning = report.warnings[0]
    assert warning.startswith(
        f"the file's robot config {doctored_file.parent / 'robot.yaml'} differs from the "
        "bundled robot 'panda': velocity limits panda_joint1 1e+09 (bundled 2.175), "
        "panda_joint2 1e+09 (bundled 2.175), panda_joint3 1e+09 (bundled 2.175) and 5 more; "
        "acceleration limits panda_joint1 1e+09 (bundled 15), "
    )
    assert warning.endswith("; check with --robot panda to use the bundled one")


def test_a_doctored_robot_config_is_rejected_with_robot_panda(doctored_file):
    report = check_solution_file(doctored_file, robot="panda")
    assert not report.ok and report.warnings == []
    assert kinds(report) == {"velocity_limit", "acceleration_limit"}
    assert report.notes[0].startswith("checked against robot 'panda' (")


def test_the_cli_warns_and_rejects(doctored_file):
    result = runner.invoke(app, ["check", str(doctored_file)])
    assert result.exit_code == 0, result.output
    assert "warning: the file's robot config " in result.stdout
    result = runner.invoke(app, ["check", str(doctored_file), "--robot", "panda"])
    assert result.exit_code == 1, result.output
    assert "warning:" not in result.stdout
    assert "velocity of panda_joint" in result.stdout
    assert result.stdout.splitlines()[-1] == "0 of 1 solution(s) valid"


def test_the_robot_can_be_a_config_path(panda, doctored_file):
    report = check_solution_file(doctored_file, robot=panda.config_path)
    assert not report.ok and "velocity_limit" in kinds(report)


def test_the_bundled_config_itself_gives_no_warning(panda, tmp_path):
    data = build.simple_move(panda).model_dump(mode="json", exclude_none=True)
    data["robot"]["config"] = str(panda.config_path)
    path = tmp_path / "solution.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    report = check_solution_file(path)
    assert report.ok and report.warnings == []


def test_zeroed_velocities_are_rejected(panda):
    data = build.simple_move(panda).model_dump(mode="json", exclude_none=True)
    for point in data["solutions"][0]["segments"][0]["points"]:
        point["velocities"] = [0.0] * len(point["velocities"])
    report = check_document(parse_solution(data))
    assert kinds(report) == {"derivatives"}
    first = report.findings[0]
    assert first.message.startswith(
        "velocities of panda_joint1 do not match its positions between t=0.0197s and "
        "t=0.0394s: the positions move at "
    )
    assert first.message.endswith(
        "rad/s on average, the stored velocities average 0 "
        "(tolerance 0.0746: acceleration limit × Δt / 4)"
    )


def test_swapped_solutions_are_rejected(panda):
    data = build.simple_move(panda).model_dump(mode="json", exclude_none=True)
    cheap = json.loads(json.dumps(data["solutions"][0]))
    dear = json.loads(json.dumps(cheap))
    dear["cost"] = cheap["cost"] + 1.0
    data["solutions"] = [dear, cheap]
    report = check_document(parse_solution(data))
    assert [str(f) for f in report.findings] == [
        f"solution 1: solutions are not sorted by cost: solution 1 has cost {cheap['cost']:.6g}, "
        f"lower than solution 0's {dear['cost']:.6g} (the best must come first)"
    ]
    assert [s.ok for s in report.solutions] == [True, False]
    assert check_document(parse_solution(data), solution=0).ok
    data["solutions"] = [cheap, dear]
    assert check_document(parse_solution(data)).ok


def test_solutions_taskc_writes_pass(panda, tmp_path):
    """A TOPPRA-timed file written by taskc itself agrees with its own derivatives."""
    from taskc.record.solution_file import TrajectorySegment
    from taskc.robot.trajectory import JointTrajectory
    from taskc.timing import time_parameterize

    start, goal = build.move_states(panda)
    first, last = build.arm_values(panda, start), build.arm_values(panda, goal)
    bend = (first + last) / 2 + [0.2, -0.1, 0.0, 0.1, 0.0, 0.0, 0.0]
    idx = [panda.joint_index(n) for n in build.ARM]
    for sample_dt in (None, 0.01):
        timed = time_parameterize(
            JointTrajectory(build.ARM, [first, bend, last]),
            panda.velocity_limits[idx],
            panda.acceleration_limits[idx],
            sample_dt=sample_dt,
        )
        assert timed.success, timed.comment
        segment = TrajectorySegment.from_trajectory("move", timed.trajectory)
        document = build.document(panda, build.table_scene(panda), start, [segment])
        path = write_solution_file(tmp_path / "solution.json", document)
        report = check_solution_file(path)
        assert report.ok, [str(f) for f in report.findings]
