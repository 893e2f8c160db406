"""Errors that are not at a place in a file carry no fake ``:0:0`` position."""

from __future__ import annotations

from pathlib import Path

from typer.testing import CliRunner

from taskc.cli.app import app

runner = CliRunner()


def test_a_missing_task_file_is_named_without_a_position(tmp_path: Path) -> None:
    missing = tmp_path / "nothere.yaml"
    result = runner.invoke(app, ["validate", str(missing)])
    assert result.exit_code == 1
    assert result.stdout.splitlines()[0] == f"{missing}: error: no such file: '{missing}'"


def test_an_unknown_robot_for_check_is_named_without_a_position(tmp_path: Path) -> None:
    solution = Path(__file__).parents[2] / "docs" / "solution-format.md"
    text = solution.read_text(encoding="utf-8").split("```json\n")[2].split("```")[0]
    path = tmp_path / "solution.json"
    path.write_text(text, encoding="utf-8")
    result = runner.invoke(app, ["check", str(path), "--robot", "pandaa"])
    assert result.exit_code == 1
    assert result.stderr.splitlines()[0] == (
        "pandaa: error: unknown robot 'pandaa' (did you mean 'panda'?); "
        "give a bundled robot's name or a path to a config .yaml"
    )
