"""The examples of docs/robots.md run: its task files validate, its import command works."""

from __future__ import annotations

import re
import shlex
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from taskc.cli.app import app
from taskc.robot import load_robot

ROOT = Path(__file__).resolve().parents[2]
DOC = ROOT / "docs" / "robots.md"
BLOCK = re.compile(r"^```(yaml|sh)\n(.*?)^```$", re.S | re.M)
BLOCKS = BLOCK.findall(DOC.read_text(encoding="utf-8"))
TASKS = [text for kind, text in BLOCKS if kind == "yaml" and text.startswith("# task")]


@pytest.fixture
def workspace(tmp_path: Path) -> Path:
    """A folder with the docs' relative paths: tests/data/moveit."""
    shutil.copytree(ROOT / "tests" / "data" / "moveit", tmp_path / "tests" / "data" / "moveit")
    return tmp_path


def test_examples_are_there() -> None:
    assert len(TASKS) == 2
    assert sum(kind == "sh" for kind, _ in BLOCKS) == 1


@pytest.mark.parametrize("text", TASKS, ids=[t.splitlines()[0] for t in TASKS])
def test_task_example_validates_and_plans(workspace: Path, text: str) -> None:
    task = workspace / "task.yaml"
    task.write_text(text, encoding="utf-8")
    runner = CliRunner()
    result = runner.invoke(app, ["validate", str(task)])
    assert result.exit_code == 0, result.output
    out = workspace / "out"
    result = runner.invoke(app, ["plan", str(task), "--no-record", "-o", str(out)])
    assert result.exit_code == 0, result.output
    result = runner.invoke(app, ["check", str(out / "solution.json")])
    assert result.exit_code == 0, result.output


def test_import_example_runs(workspace: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    [command] = [text for kind, text in BLOCKS if kind == "sh"]
    argv = shlex.split(command)
    assert argv[:3] == ["taskc", "robots", "import"]
    monkeypatch.chdir(workspace)
    result = CliRunner().invoke(app, argv[1:])
    assert result.exit_code == 0, result.output
    robot = load_robot(workspace / "mini_arm.yaml")
    assert set(robot.groups) == {"arm", "wrist", "gripper", "arm_gripper"}
