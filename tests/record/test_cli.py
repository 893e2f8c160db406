"""``taskc view`` and ``taskc inspect``: exit codes and what a user reads."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from taskc.cli import cmd_view
from taskc.cli.app import app

from .conftest import Recorded
from .record_task import FAILURE_COMMENT

runner = CliRunner()


@pytest.fixture
def spawned(monkeypatch: pytest.MonkeyPatch) -> list[tuple[str, Path]]:
    calls: list[tuple[str, Path]] = []

    def fake(binary: str, file: Path) -> int:
        calls.append((binary, file))
        return 0

    monkeypatch.setattr(cmd_view, "spawn_viewer", fake)
    return calls


def test_view_missing_file(tmp_path: Path, spawned: list[tuple[str, Path]]) -> None:
    result = runner.invoke(app, ["view", str(tmp_path / "missing.rrd")])
    assert result.exit_code == 1
    assert result.stderr.strip() == f"{tmp_path / 'missing.rrd'}: error: file not found"
    assert spawned == []


def test_view_non_recording(tmp_path: Path, spawned: list[tuple[str, Path]]) -> None:
    path = tmp_path / "plan.rrd"
    path.write_text("not a recording\n")
    result = runner.invoke(app, ["view", str(path)])
    assert result.exit_code == 1
    assert result.stderr.startswith(f"{path}: error: not a rerun recording (.rrd): ")
    assert spawned == []


def test_view_spawns_the_viewer(recorded: Recorded, spawned: list[tuple[str, Path]]) -> None:
    result = runner.invoke(app, ["view", str(recorded.path)])
    assert result.exit_code == 0, result.output
    ((binary, file),) = spawned
    assert Path(binary).name == "rerun" and Path(binary).is_file()
    assert file == recorded.path


def test_inspect_tree(recorded: Recorded) -> None:
    result = runner.invoke(app, ["inspect", str(recorded.path)])
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert lines[0].split() == ["stage", "✓", "✗", "time"]
    approach = next(line for line in lines if "approach object" in line)
    assert approach.split()[2:4] == ["2", "1"]
    assert "3 solution(s) recorded on timelines solution_1, solution_2, solution_3" in lines


def test_inspect_stage_lists_attempts(recorded: Recorded) -> None:
    result = runner.invoke(app, ["inspect", str(recorded.path), "approach object"])
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert lines[0].startswith("pick object/approach object: 2 ✓, 1 ✗, ")
    failures = [line for line in lines if " ✗ " in line]
    assert len(failures) == 1 and FAILURE_COMMENT in failures[0] and " inf " in failures[0]
    assert len([line for line in lines if " ✓ " in line]) == 2


def test_inspect_unknown_stage(recorded: Recorded) -> None:
    result = runner.invoke(app, ["inspect", str(recorded.path), "aproach object"])
    assert result.exit_code == 1
    assert result.stderr.strip() == (
        f"{recorded.path}: error: unknown stage 'aproach object' "
        "(did you mean 'pick object/approach object'?)"
    )


def test_inspect_missing_file(tmp_path: Path) -> None:
    result = runner.invoke(app, ["inspect", str(tmp_path / "plan.rrd")])
    assert result.exit_code == 1
    assert result.stderr.strip() == f"{tmp_path / 'plan.rrd'}: error: file not found"


def test_inspect_solution_file(tmp_path: Path) -> None:
    document = {
        "format": "taskc.solution/1",
        "task": "demo",
        "robot": {"name": "panda"},
        "joint_names": ["j1"],
        "start": {"positions": [0.0]},
        "solutions": [],
        "statistics": {
            "planning_time_s": 0.5,
            "stages": [
                {"path": "", "solutions": 0, "failures": 0, "time_s": 0.5},
                {"path": "grasp", "solutions": 0, "failures": 7, "time_s": 0.4},
            ],
        },
    }
    path = tmp_path / "solution.json"
    path.write_text(json.dumps(document))
    result = runner.invoke(app, ["inspect", str(path)])
    assert result.exit_code == 0, result.output
    assert any(line.split()[:3] == ["grasp", "0", "7"] for line in result.stdout.splitlines())
    assert "0 solution(s)" in result.stdout
    stage = runner.invoke(app, ["inspect", str(path), "grasp"])
    assert stage.exit_code == 0
    assert stage.stdout.splitlines()[0].startswith("grasp: 0 ✓, 7 ✗")
