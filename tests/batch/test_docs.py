"""The examples of docs/batch.md: the task, the sweeps, the CSV table, the messages, the Python."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from taskc.batch.sweep import load_sweep
from taskc.check import check_solution_file
from taskc.compiler.validation import validate_task_file

ROOT = Path(__file__).parents[2]
DOC = ROOT / "docs" / "batch.md"
BLOCK = re.compile(r"^```(yaml|python|csv|text)\n(.*?)^```$", re.S | re.M)


def blocks(kind: str) -> list[str]:
    return [text for k, text in BLOCK.findall(DOC.read_text(encoding="utf-8")) if k == kind]


def test_the_task_example_is_valid_and_its_messages_are_what_validate_prints(
    tmp_path: Path,
) -> None:
    task = blocks("yaml")[0]
    path = tmp_path / "task.yaml"
    path.write_text(task, encoding="utf-8")
    assert [str(d) for d in validate_task_file(path)] == []
    expected = blocks("text")[0].splitlines()
    found = []
    for text, params in [
        (task.replace("object_x: 0.5", "object_x: abc"), {}),
        (task.replace("$object_y,", "$objet_y,"), {}),
        (task, {"object_x": "abc"}),
    ]:
        path.write_text(text, encoding="utf-8")
        origins = {"object_x": "given by --param object_x"}
        found += [
            str(d).replace(str(path), "task.yaml")
            for d in validate_task_file(path, params=params, origins=origins)
            if d.severity == "error"
        ]
    assert found == expected


@pytest.mark.parametrize("index", [1, 2, 3, 4])
def test_the_sweep_examples_load(tmp_path: Path, index: int) -> None:
    shutil.copy(ROOT / "tasks" / "pick_place_param.yaml", tmp_path)
    (tmp_path / "sweeps").mkdir()
    (tmp_path / "sweeps" / "positions.csv").write_text(blocks("csv")[0], encoding="utf-8")
    path = tmp_path / "sweeps" / "sweep.yaml"
    path.write_text(blocks("yaml")[index], encoding="utf-8")
    sweep = load_sweep(path)
    assert sweep.variants
    assert {n for v in sweep.variants for n in v.parameters} <= {"object_x", "object_y"}


def test_the_bundled_grid_is_the_documented_one() -> None:
    bundled = (ROOT / "tasks" / "sweeps" / "pick_place_grid.yaml").read_text(encoding="utf-8")
    documented = blocks("yaml")[1]
    assert documented.splitlines()[1:] == [
        line.split("  #")[0].rstrip() for line in bundled.splitlines() if not line.startswith("#")
    ]


@pytest.mark.slow
def test_the_python_example_runs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    shutil.copytree(ROOT / "tasks", tmp_path / "tasks")
    monkeypatch.chdir(tmp_path)
    namespace: dict[str, object] = {"__name__": "__main__"}
    exec(blocks("python")[0], namespace)
    result = namespace["result"]
    counts = result.counts()  # type: ignore[attr-defined]
    assert counts == {"solved": 9, "no_solution": 3, "error": 0}
    assert namespace["table"].num_rows == 12  # type: ignore[attr-defined]
    out = tmp_path / "runs" / "grid"
    for row in result:  # type: ignore[attr-defined]
        if row["parameters"]["object_x"] > 1.0:  # beyond the Panda's reach
            assert row["status"] == "no_solution"
            assert row["failing_stage"] == "pick object/grasp pose IK"
        else:
            assert row["status"] == "solved", row
            report = check_solution_file(out / row["id"] / "solution.json")
            assert report.ok, report.lines()
