"""``taskc check FILE``: summaries, findings and exit codes, through typer's CliRunner."""

from __future__ import annotations

import json

import pytest
import solution_builders as build
from typer.testing import CliRunner

from taskc.cli.app import app
from taskc.record.solution_file import write_solution_file

runner = CliRunner()


@pytest.fixture(scope="module")
def pick_file(panda, tmp_path_factory):
    return write_solution_file(tmp_path_factory.mktemp("pick") / "solution.json", build.pick(panda))


def run(*args: str):
    result = runner.invoke(app, ["check", *args])
    assert result.exception is None or isinstance(result.exception, SystemExit), result.exception
    return result


def test_a_valid_file_exits_0_with_a_summary(pick_file):
    result = run(str(pick_file))
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert lines[0] == f"{pick_file}: task 'pick' on robot 'panda'"
    assert lines[1].startswith("solution 0: cost 2.486, 2.486 s, 4 motions, 3 scene changes, ")
    assert lines[1].endswith(" states checked: ok")
    assert lines[-1] == "1 of 1 solution(s) valid"


def test_one_solution_can_be_chosen(pick_file):
    assert run(str(pick_file), "--solution", "0").exit_code == 0
    result = run(str(pick_file), "--solution", "3")
    assert result.exit_code == 1
    assert "solutions: solution 3 does not exist; the file has 1 (0 to 0)" in result.stderr


def test_an_invalid_solution_exits_1_and_lists_the_findings(panda, tmp_path):
    path = write_solution_file(tmp_path / "bad.json", build.pick(panda, obstacle=True))
    result = run(str(path))
    assert result.exit_code == 1
    assert "solution 0: cost 2.486" in result.stdout
    assert "1 finding(s)" in result.stdout
    assert (
        "  solution 0, segment 4 'move to place' t=0.634s: "
        "object (held by panda_hand) collides with obstacle"
    ) in result.stdout.splitlines()
    assert result.stdout.splitlines()[-1] == "0 of 1 solution(s) valid"


def test_bad_json_exits_1_with_line_and_column(tmp_path):
    path = tmp_path / "broken.json"
    path.write_text('{"format": "taskc.solution/1",\n "task": }\n')
    result = run(str(path))
    assert result.exit_code == 1
    assert f"{path}:2:10: error: invalid JSON: Expecting value" in result.stderr
    assert "Traceback" not in result.output


def test_a_missing_key_exits_1_naming_its_path(pick_file, tmp_path):
    data = json.loads(pick_file.read_text())
    del data["start"]
    del data["solutions"][0]["segments"][3]["points"][2]["t"]
    path = tmp_path / "missing.json"
    path.write_text(json.dumps(data))
    result = run(str(path))
    assert result.exit_code == 1
    assert result.stderr.splitlines() == [
        f"{path}: error: start: required key is missing",
        f"{path}: error: solutions[0].segments[3].points[2].t: required key is missing",
        f"{path}: not checked: the file is invalid",
    ]


def test_a_file_of_another_format_is_refused(tmp_path):
    path = tmp_path / "other.json"
    path.write_text('{"format": "something/2"}')
    result = run(str(path))
    assert result.exit_code == 1
    assert (
        f"{path}: error: format: not a taskc solution file: it has format 'something/2'; "
        "expected 'taskc.solution/2' (or 'taskc.solution/1')"
    ) in result.stderr


def test_a_missing_file_is_a_clear_error(tmp_path):
    result = run(str(tmp_path / "nope.json"))
    assert result.exit_code == 1
    assert f"{tmp_path / 'nope.json'}: error: file not found" in result.stderr


def test_a_malformed_scene_is_reported_with_its_path(pick_file, tmp_path):
    data = json.loads(pick_file.read_text())
    data["scene"]["objects"]["table"]["pose"]["quat"] = [0, 0, 0, 2]
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(data))
    result = run(str(path))
    assert result.exit_code == 1
    assert (
        f"{path}: error: scene.objects.table.pose.quat: quat must be a unit quaternion; "
        "its norm is 2"
    ) in result.stderr
