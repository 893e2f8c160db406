"""Every task file plans, and its solutions pass ``taskc check``, with 1, 2 and 3 workers."""

from __future__ import annotations

from pathlib import Path

import pytest

import taskc

ROOT = Path(__file__).resolve().parents[2]
TASKS = sorted((ROOT / "tasks").glob("*.yaml"))

pytestmark = pytest.mark.slow


def test_the_task_folder_is_found() -> None:
    assert len(TASKS) >= 20


@pytest.mark.parametrize("jobs", [1, 2, 3])
@pytest.mark.parametrize("path", TASKS, ids=lambda p: p.stem)
def test_the_task_plans_and_its_solution_checks(path: Path, jobs: int) -> None:
    result = taskc.load(path).plan(max_solutions=1, seed=1, jobs=jobs)
    assert result.status == "solved", result.failure
    assert len(result.solutions) == 1
    report = taskc.check(result, task=path)
    assert report.valid, "\n".join(report.lines())
