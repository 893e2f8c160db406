"""Parallel search on the example tasks: the same solutions with 1, 2 and 3 worker processes."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from taskc.compiler.build import compile_task
from taskc.core import Task
from taskc.parallel import ProcessExecutor
from taskc.spec import load_task

ROOT = Path(__file__).resolve().parents[2]

pytestmark = pytest.mark.slow


def _untimed_copy(name: str, tmp_path: Path) -> Path:
    """The task with 30 s sampling-planner limits: results then depend on the seed alone.

    RRTConnect's path depends only on its seed when it finishes in time; at the
    file's 1 s a loaded machine can make an attempt time out in one run and
    not in another, whatever the number of workers.
    """
    data = yaml.safe_load((ROOT / "tasks" / name).read_text())
    sampling = [s for s in data["planners"].values() if "ompl" in s]
    assert sampling
    for settings in sampling:
        settings["timeout"] = 30
    copy = tmp_path / name
    copy.write_text(yaml.safe_dump(data, sort_keys=False))
    return copy


def _solutions(task: Task) -> list[tuple[float, list[bytes]]]:
    """Each solution's cost and the exact waypoints of its motions."""
    found = []
    for solution in task.solutions:
        motions = []
        for sub in solution.sub_trajectories():
            trajectory = getattr(sub, "trajectory", None)
            if trajectory is not None:
                motions.append(np.asarray(trajectory.positions).tobytes())
        found.append((solution.cost, motions))
    return found


def _plan(path: Path, jobs: int, max_solutions: int = 0) -> list[tuple[float, list[bytes]]]:
    compiled = compile_task(load_task(path), seed=3)
    if jobs == 1:
        compiled.task.plan(max_solutions)
    else:
        with ProcessExecutor(compiled.task, compiled.robot, jobs) as executor:
            compiled.task.plan(max_solutions)
        assert executor.jobs_remote > 0
    return _solutions(compiled.task)


def test_exhaustive_bimanual_pick_is_the_same_for_1_2_and_3_workers(tmp_path: Path) -> None:
    path = _untimed_copy("bimanual_pick.yaml", tmp_path)
    serial = _plan(path, 1)
    assert len(serial) > 20
    assert _plan(path, 2) == serial
    assert _plan(path, 3) == serial


def test_first_solutions_of_pick_place_are_the_serial_ones(tmp_path: Path) -> None:
    path = _untimed_copy("pick_place.yaml", tmp_path)
    serial = _plan(path, 1, max_solutions=3)
    assert len(serial) == 3
    assert _plan(path, 2, max_solutions=3) == serial
