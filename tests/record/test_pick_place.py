"""``pick_place`` with the object out of reach: the recording shows which stage failed and why."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from taskc.cli.app import app
from taskc.record.rerun_recorder import record_plan
from taskc.record.rrd_reader import read_recording

TASK = Path(__file__).resolve().parents[2] / "tasks" / "pick_place.yaml"
NEAR = ("xyz: [0.5, -0.25, -0.05]", "xyz: [0.5, -0.25, 0.125]")
FAR = ("xyz: [1.25, -0.25, -0.05]", "xyz: [1.25, -0.25, 0.125]")


@pytest.fixture(scope="module")
def out_of_reach(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from taskc.compiler.build import compile_task
    from taskc.spec.validate import load_task

    text = TASK.read_text()
    for near, far in zip(NEAR, FAR, strict=True):
        assert text.count(near) == 1
        text = text.replace(near, far)
    compiled = compile_task(load_task(TASK, text))
    assert not compiled.task.plan(max_solutions=1, timeout=60)
    path = tmp_path_factory.mktemp("far") / "plan.rrd"
    record_plan(path, robot=compiled.robot, start_scene=compiled.start_scene, task=compiled.task)
    return path


def test_failing_stage_attempts_and_comments_are_recorded(out_of_reach: Path) -> None:
    summary = read_recording(out_of_reach)
    assert summary.solutions == []
    failing = [s for s in summary.stages if s.num_solutions == 0 and s.num_failures > 0]
    assert failing, "some stage failed without any solution"
    stage = failing[0]
    attempts = summary.attempts[stage.path]
    assert len(attempts) == stage.num_failures
    assert all(a.failed and a.comment for a in attempts)
    assert all(any(a.comment in t for t in summary.texts) for a in attempts)


def test_inspect_names_the_failing_stage(out_of_reach: Path) -> None:
    result = CliRunner().invoke(app, ["inspect", str(out_of_reach)])
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    flagged = [line for line in lines if line.endswith("◀")]
    assert flagged
    summary = read_recording(out_of_reach)
    failing = next(s for s in summary.stages if s.num_solutions == 0 and s.num_failures > 0)
    assert f"failing stage: {failing.path} (0 ✓, {failing.num_failures} ✗)" in lines
    first = summary.attempts[failing.path][0].comment
    assert f"  ✗ {first}" in lines
