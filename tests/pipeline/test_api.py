"""The Python API: loading, ``from_dict`` and ``to_yaml``, planning, checking."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

import taskc
from taskc.compiler.validation import validate_task_file

ROOT = Path(__file__).resolve().parents[2]
TASKS = sorted((ROOT / "tasks").glob("*.yaml"))
CLI_TASKS = ROOT / "tests" / "cli" / "tasks"
MERGER = ROOT / "tasks" / "merger.yaml"


def without_timing(text: str) -> dict:
    data = json.loads(text)
    data["statistics"]["planning_time_s"] = 0.0
    for stage in data["statistics"]["stages"]:
        stage["time_s"] = 0.0
    return data


# ---------------------------------------------------------------- loading


def test_an_invalid_file_raises_what_validate_prints() -> None:
    file = CLI_TASKS / "invalid.yaml"
    with pytest.raises(taskc.TaskError) as caught:
        taskc.load(file)
    assert caught.value.diagnostics == validate_task_file(file)
    lines = [str(d) for d in caught.value.diagnostics]
    assert lines[0].startswith(f"{file}:10:12: error: stages[1].group: unknown group 'armm'")


def test_a_missing_file_is_a_task_error(tmp_path: Path) -> None:
    with pytest.raises(taskc.TaskError) as caught:
        taskc.load(tmp_path / "nope.yaml")
    [d] = caught.value.diagnostics
    assert d.file == str(tmp_path / "nope.yaml") and d.severity == "error"


def test_a_scene_error_is_located(tmp_path: Path) -> None:
    file = tmp_path / "scene.yaml"
    file.write_text(
        "task: s\nrobot: panda\nstart: ready\nscene:\n  objects:\n"
        "    box: {box: [0.1, 0.1, 0.1], pose: {frame: nowhere, xyz: [0.5, 0, 0.3]}}\n"
        "stages:\n  - current_state: current\n"
    )
    with pytest.raises(taskc.TaskError) as caught:
        taskc.load(file)
    [d] = caught.value.diagnostics
    assert (d.file, d.line, d.column, d.path) == (str(file), 6, 47, "scene.objects.box.pose.frame")
    assert d.message.startswith("unknown frame 'nowhere'")


def test_a_missing_mesh_is_located_at_load(tmp_path: Path) -> None:
    file = tmp_path / "mesh.yaml"
    file.write_text(
        "task: s\nrobot: panda\nstart: ready\nscene:\n  objects:\n"
        "    part: {mesh: {file: nope.stl}, pose: {xyz: [0.5, 0, 0.3]}}\n"
        "stages:\n  - current_state: current\n"
    )
    with pytest.raises(taskc.TaskError) as caught:
        taskc.load(file)
    [d] = caught.value.diagnostics
    assert (d.file, d.line) == (str(file), 6) and d.column > 0
    assert d.path.startswith("scene.objects.part.mesh") and "nope.stl" in d.message


def test_parameters_replace_their_defaults() -> None:
    param_task = ROOT / "tasks" / "pick_place_param.yaml"
    task = taskc.load(param_task, params={"object_x": 0.45})
    assert task.spec.scene.objects["object"].pose.xyz == (0.45, -0.25, 0.125)
    assert taskc.load(param_task).spec.scene.objects["object"].pose.xyz == (0.5, -0.25, 0.125)
    with pytest.raises(taskc.TaskError) as caught:
        taskc.load(param_task, params={"objectx": 0.45})
    [d] = caught.value.diagnostics
    assert (d.line, d.column) == (8, 1)
    assert d.message == (
        "cannot set parameter 'objectx' (given by taskc.load): unknown parameter 'objectx' "
        "(did you mean 'object_x'?)"
    )
    assert taskc.load(MERGER, params={}) == taskc.load(MERGER)


@pytest.mark.parametrize("file", TASKS, ids=[f.name for f in TASKS])
def test_to_yaml_then_load_gives_an_equal_task(file: Path, tmp_path: Path) -> None:
    task = taskc.load(file)
    again = tmp_path / file.name
    again.write_text(task.to_yaml(), encoding="utf-8")
    assert taskc.load(again) == task
    assert taskc.Task.from_dict(task.to_dict(), source=file) == task


def test_from_dict_validates_like_a_file() -> None:
    data = yaml.safe_load(MERGER.read_text())
    data["stages"][1]["stages"][1]["group"] = "panda_armm"
    with pytest.raises(taskc.TaskError) as caught:
        taskc.Task.from_dict(data, source=MERGER)
    [d] = caught.value.diagnostics
    assert (d.file, d.path) == (str(MERGER), "stages[1].stages[1].group")
    assert d.message.startswith("unknown group 'panda_armm'")
    assert d.line > 0 and d.column > 0
    with pytest.raises(taskc.TaskError):
        taskc.Task.from_dict(["not", "a", "mapping"])  # type: ignore[arg-type]


def test_strings_that_look_like_numbers_stay_strings() -> None:
    data = yaml.safe_load(MERGER.read_text())
    data["task"] = "1e3"
    assert taskc.Task.from_dict(data, source=MERGER).name == "1e3"
    data["task"] = "0o17"
    assert taskc.Task.from_dict(data, source=MERGER).name == "0o17"


# ---------------------------------------------------------------- planning


@pytest.mark.slow
def test_a_task_from_dict_plans_like_its_file() -> None:
    from_file = taskc.load(MERGER).plan(seed=4)
    data = yaml.safe_load(MERGER.read_text(encoding="utf-8"))
    from_dict = taskc.Task.from_dict(data, source=MERGER).plan(seed=4)
    assert from_file.status == from_dict.status == "solved"
    assert without_timing(from_dict.to_json()) == without_timing(from_file.to_json())


@pytest.mark.slow
def test_plan_result_arrays_and_order() -> None:
    result = taskc.load(MERGER).plan(max_solutions=1, seed=2)
    assert result.solved and result.failure == "" and result.seed == 2
    [best] = result.solutions
    [motion] = best.motions
    assert motion.stage == "move hand and arm"
    assert len(motion.joint_names) == 8  # the arm's 7 joints and the hand's (a mimic aside)
    n = len(motion.t)
    for array in (motion.positions, motion.velocities, motion.accelerations):
        assert array.shape == (n, len(motion.joint_names))
    assert motion.t[0] == 0.0 and np.all(np.diff(motion.t) > 0)
    assert best.duration_s == pytest.approx(motion.duration_s)
    assert result.statistics.stages[0].path == ""
    assert taskc.check(result).valid


@pytest.mark.slow
def test_solutions_are_cost_sorted() -> None:
    result = taskc.load(ROOT / "tasks" / "pick_place.yaml").plan(max_solutions=3, seed=1)
    costs = [s.cost for s in result.solutions]
    assert len(costs) >= 2 and costs == sorted(costs)


def test_jobs_below_one_are_refused() -> None:
    task = taskc.load(MERGER)
    with pytest.raises(ValueError, match=r"jobs=0: give 1 \(this process alone\) or more"):
        task.plan(jobs=0)


@pytest.mark.slow
def test_worker_processes_give_the_same_solutions() -> None:
    task = taskc.load(MERGER)
    serial = task.plan(seed=2, jobs=1)
    parallel = task.plan(seed=2, jobs=2)
    assert serial.solutions
    assert [s.cost for s in parallel.solutions] == [s.cost for s in serial.solutions]
    for a, b in zip(parallel.solutions, serial.solutions, strict=True):
        for m, n in zip(a.motions, b.motions, strict=True):
            assert m.joint_names == n.joint_names
            np.testing.assert_array_equal(m.positions, n.positions)
            np.testing.assert_array_equal(m.t, n.t)


@pytest.mark.slow
def test_no_solution_explains_the_failing_stage() -> None:
    result = taskc.load(CLI_TASKS / "unreachable.yaml").plan()
    assert result.status == "failed" and not result.solved
    assert result.solutions == ()
    assert result.failure.startswith("Failing stage:")
    assert "out of reach/reach far goal (0/1): " in result.failure
    assert result.summary().startswith("no solution (failed) after ")


@pytest.mark.slow
def test_progress_is_called_with_the_task_being_planned() -> None:
    seen: list[tuple[str, int]] = []
    taskc.load(MERGER).plan(progress=lambda t: seen.append((t.name, t.num_solutions)))
    assert seen and seen[0][0] == "merger" and seen[-1][1] >= 1


@pytest.mark.slow
def test_the_script_of_the_api_page(tmp_path: Path) -> None:
    result = taskc.load(ROOT / "tasks" / "pick_place.yaml").plan(max_solutions=3, seed=1)
    saved = result.save(str(tmp_path))
    assert saved.solution == tmp_path / "solution.json" and saved.recording is None
    assert taskc.check(str(tmp_path) + "/solution.json").valid
    assert len(result.solutions) == 3


def test_check_of_an_invalid_file_is_a_task_error(tmp_path: Path) -> None:
    bad = tmp_path / "solution.json"
    bad.write_text("{\n  nope\n")
    with pytest.raises(taskc.TaskError) as caught:
        taskc.check(bad)
    assert caught.value.diagnostics[0].line == 2


# ---------------------------------------------------------------- the CLI is the API


@pytest.mark.slow
@pytest.mark.parametrize("file", TASKS, ids=[f.name for f in TASKS])
def test_cli_and_api_write_the_same_solution_file(file: Path, tmp_path: Path) -> None:
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "taskc",
            "plan",
            str(file),
            "--seed",
            "7",
            "--no-record",
            "--max-solutions",
            "1",
            "--out",
            str(tmp_path / "cli"),
        ],
        capture_output=True,
        text=True,
        timeout=900,
        check=False,
    )
    assert done.returncode in (0, 3), done.stderr
    result = taskc.load(file).plan(seed=7, max_solutions=1)
    result.save(tmp_path / "api")
    cli = (tmp_path / "cli" / "solution.json").read_text()
    api = (tmp_path / "api" / "solution.json").read_text()
    assert without_timing(api) == without_timing(cli)


# ---------------------------------------------------------------- saving and signals


@pytest.mark.slow
def test_interrupts_stop_the_search_and_keep_what_was_found(tmp_path: Path) -> None:
    import os
    import signal

    from tests.cli.test_plan import connect_task

    task = taskc.load(connect_task(tmp_path / "twenty.yaml", 20))

    def press_ctrl_c(planned: taskc.PlanProgress) -> None:
        if planned.num_solutions == 1:
            os.kill(os.getpid(), signal.SIGINT)

    with taskc.Interrupts() as interrupts:
        result = task.plan(max_solutions=0, progress=press_ctrl_c, interrupts=interrupts)
        saved = result.save(tmp_path / "out", interrupts=interrupts)
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    assert interrupts.exit_code == 130 and result.signal == signal.SIGINT
    assert result.status == "interrupted" and 1 <= len(result.solutions) < 20
    assert "before it was interrupted" in result.summary()
    assert saved.solution is not None and taskc.check(saved.solution).valid


@pytest.mark.slow
def test_saving_without_a_recording_removes_a_stale_one(tmp_path: Path) -> None:
    out = tmp_path / "out"
    out.mkdir()
    (out / "plan.rrd").write_bytes(b"an earlier run's recording")
    saved = taskc.load(CLI_TASKS / "tiny.yaml").plan().save(out)
    assert not (out / "plan.rrd").exists()
    assert saved.notes == (f"note: removed {out / 'plan.rrd'} of an earlier run",)
    assert sorted(p.name for p in out.iterdir()) == ["solution.json"]


@pytest.mark.slow
def test_saving_into_a_file_is_a_task_error(tmp_path: Path) -> None:
    blocker = tmp_path / "a-file"
    blocker.write_text("x\n")
    result = taskc.load(CLI_TASKS / "tiny.yaml").plan()
    with pytest.raises(taskc.TaskError) as caught:
        result.save(blocker)
    assert caught.value.diagnostics[0].message == f"'{blocker}' exists and is not a directory"
