"""``taskc batch`` end to end: real worker processes, real Ray, real signals, real planning."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

import taskc
from taskc.batch.results import RESULTS_FILE
from taskc.batch.runner import Event

ROOT = Path(__file__).parents[2]
TASKS = Path(__file__).parent / "tasks"
FAST_GRID = TASKS / "sampled_grid.yaml"
MAIN = "import sys; from taskc.cli.app import main; sys.argv[0] = 'taskc'; main()"

pytestmark = pytest.mark.slow


def pick_place_sweep(folder: Path) -> Path:
    """4 variants of tasks/pick_place_param.yaml: two reachable, two out of reach."""
    path = folder / "sweep.yaml"
    path.write_text(
        f"task: {ROOT / 'tasks' / 'pick_place_param.yaml'}\n"
        "seed: 2\nmax_solutions: 1\ntimeout: 60\n"
        "grid:\n  object_x: [0.5, 1.2]\n  object_y: [-0.25, 0.0]\n",
        encoding="utf-8",
    )
    return path


def lines(out: Path) -> list[dict[str, Any]]:
    return [json.loads(line) for line in (out / RESULTS_FILE).read_text().splitlines()]


def without_times(value: Any) -> Any:
    """A solution document without its timing fields (``*time_s``)."""
    if isinstance(value, dict):
        return {k: without_times(v) for k, v in value.items() if not k.endswith("time_s")}
    if isinstance(value, list):
        return [without_times(v) for v in value]
    return value


@pytest.fixture(scope="module")
def local_run(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Any]:
    folder = tmp_path_factory.mktemp("local")
    out = folder / "out"
    return out, taskc.batch(pick_place_sweep(folder), out=out, jobs=2)


def test_statuses_and_the_failing_stage(local_run: tuple[Path, Any]) -> None:
    out, result = local_run
    rows = {r["id"]: r for r in result}
    assert [r["id"] for r in lines(out)] == ["0", "1", "2", "3"]  # sweep order at the end
    assert {i: r["status"] for i, r in rows.items()} == {
        "0": "solved",
        "1": "solved",
        "2": "no_solution",
        "3": "no_solution",
    }
    for i in ("2", "3"):  # x = 1.2 m: out of reach
        assert rows[i]["failing_stage"] == "pick object/grasp pose IK"
        assert rows[i]["failure_comment"] == "angle 0: no IK found"
        assert rows[i]["solutions"] == 0 and rows[i]["best_cost"] is None
    for i in ("0", "1"):
        assert rows[i]["solutions"] == 1 and rows[i]["best_cost"] > 0
        assert rows[i]["attempts"] == 1 and rows[i]["error"] is None
    assert result.counts() == {"solved": 2, "no_solution": 2, "error": 0}
    table = result.to_arrow()
    assert table.column("status").to_pylist() == ["solved", "solved", "no_solution", "no_solution"]
    assert table.column("parameters").to_pylist()[2] == {"object_x": 1.2, "object_y": -0.25}


def test_the_robot_is_loaded_once_per_worker(local_run: tuple[Path, Any]) -> None:
    _, result = local_run
    by_worker: dict[int, list[int]] = {}
    for row in result:
        assert row["worker"]["robot_loads"] == 1
        by_worker.setdefault(row["worker"]["pid"], []).append(row["worker"]["variants"])
    assert len(by_worker) == 2  # two worker processes...
    assert max(len(v) for v in by_worker.values()) >= 2  # ...one planned several variants
    for counts in by_worker.values():
        assert sorted(counts) == list(range(1, len(counts) + 1))


def test_every_solved_variant_passes_taskc_check(local_run: tuple[Path, Any]) -> None:
    out, result = local_run
    for row in result:
        if row["status"] != "solved":
            continue
        done = subprocess.run(
            [sys.executable, "-c", MAIN, "check", str(out / row["id"] / "solution.json")],
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert done.returncode == 0, done.stdout + done.stderr


def test_ray_gives_the_same_solution_files(local_run: tuple[Path, Any], tmp_path: Path) -> None:
    pytest.importorskip("ray")
    out, local = local_run
    ray_out = tmp_path / "ray"
    # In a child process, as users run it: Ray's threads and gRPC never enter the test process,
    # whose later forks (worker pools) they would make unsafe.
    done = subprocess.run(
        [
            sys.executable,
            "-c",
            MAIN,
            "batch",
            str(pick_place_sweep(tmp_path)),
            "--out",
            str(ray_out),
            "--jobs",
            "2",
            "--ray",
            "auto",
        ],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert "2 ray workers" in done.stdout
    assert [r["status"] for r in lines(ray_out)] == [r["status"] for r in lines(out)]
    for row in local:
        mine = json.loads((out / row["id"] / "solution.json").read_text())
        theirs = json.loads((ray_out / row["id"] / "solution.json").read_text())
        # the statistics' counts can differ when a planning timeout is hit on a starved
        # machine; everything else (solutions, scene, robot, seed) is identical
        stats = [without_times(d.pop("statistics")) for d in (mine, theirs)]
        assert [s["path"] for s in stats[0]["stages"]] == [s["path"] for s in stats[1]["stages"]]
        assert without_times(theirs) == without_times(mine)


def test_a_rerun_plans_only_incomplete_variants(local_run: tuple[Path, Any]) -> None:
    out, _ = local_run
    sweep = pick_place_sweep(out.parent)
    again = taskc.batch(sweep, out=out, jobs=2)
    assert (again.planned, again.skipped) == (0, 4)
    (out / "1" / "solution.json").write_text("{", encoding="utf-8")  # a damaged file
    before = (out / "0" / "solution.json").stat().st_mtime_ns
    fixed = taskc.batch(sweep, out=out, jobs=2)
    assert (fixed.planned, fixed.skipped) == (1, 3)
    assert [r["id"] for r in lines(out)] == ["0", "1", "2", "3"]  # one line per variant
    assert json.loads((out / "1" / "solution.json").read_text())["format"] == "taskc.solution/2"
    assert (out / "0" / "solution.json").stat().st_mtime_ns == before


def test_a_killed_worker_costs_only_its_attempt(tmp_path: Path) -> None:
    killed: list[tuple[str, int]] = []

    def kill_first(event: Event) -> None:
        if event.kind == "start" and not killed and event.job is not None:
            assert event.worker is not None
            os.kill(event.worker["pid"], signal.SIGKILL)
            killed.append((event.job.variant.id, event.worker["pid"]))

    out = tmp_path / "out"
    result = taskc.batch(FAST_GRID, out=out, jobs=2, progress=kill_first)
    assert len(killed) == 1
    victim, pid = killed[0]
    rows = {r["id"]: r for r in lines(out)}
    assert len(rows) == 10 and result.planned == 10
    assert rows[victim]["attempts"] == 2
    assert rows[victim]["status"] == "solved"
    assert rows[victim]["worker"]["pid"] != pid  # retried in a fresh worker
    assert all(r["attempts"] == 1 for i, r in rows.items() if i != victim)
    assert all(r["status"] == "solved" for r in rows.values())


def run_cli(out: Path) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-c", MAIN, "batch", str(FAST_GRID), "--out", str(out), "--jobs", "1"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def test_an_interrupted_batch_resumes_with_the_same_command(tmp_path: Path) -> None:
    out = tmp_path / "out"
    process = run_cli(out)
    deadline = time.monotonic() + 240
    while time.monotonic() < deadline and process.poll() is None:
        if (out / RESULTS_FILE).is_file() and (out / RESULTS_FILE).read_text().strip():
            break
        time.sleep(0.02)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=240)
    assert process.returncode == 130, stderr
    assert "interrupted: finishing the running variants" in stderr
    first = lines(out)
    done = [r["id"] for r in first]
    assert 1 <= len(done) < 10
    for row in first:  # nothing half-done: each row has its solution file
        solution = json.loads((out / row["id"] / "solution.json").read_text())
        assert solution["seed"] == row["seed"]
    assert not [p for p in out.rglob(".*")]  # no temporary files left
    stamps = {i: (out / i / "solution.json").stat().st_mtime_ns for i in done}

    rerun = run_cli(out)
    _, stderr = rerun.communicate(timeout=400)
    assert rerun.returncode == 0, stderr
    missing = 10 - len(done)
    assert (
        f"planning {missing} of 10 variants with 1 worker, {len(done)} already complete" in stderr
    )
    assert stderr.count(" solved (") == missing  # one progress line per planned variant
    final = lines(out)
    assert final[: len(first)] == first
    assert sorted(r["id"] for r in final) == [f"{i:02d}" for i in range(10)]
    assert stamps == {i: (out / i / "solution.json").stat().st_mtime_ns for i in done}


def test_a_variant_that_raises_hangs_or_exits_is_retried_then_an_error(tmp_path: Path) -> None:
    out = tmp_path / "out"
    sweep = TASKS / "misbehave_sweep.yaml"
    try:  # the driver validates the task, which imports its plugin here too
        result = taskc.batch(sweep, out=out, jobs=2, grace_s=3.0)
        again = taskc.batch(sweep, out=out, jobs=2, grace_s=3.0)
    finally:
        from taskc.spec import registry

        if "misbehave" in registry.type_names():
            registry.unregister("misbehave")
        sys.modules.pop("tests.batch.misbehave_stage", None)
    rows = {r["id"]: r for r in lines(out)}
    assert {i: (r["status"], r["attempts"]) for i, r in rows.items()} == {
        "0": ("solved", 1),
        "1": ("error", 2),
        "2": ("error", 2),
        "3": ("error", 2),
        "4": ("solved", 1),
    }
    raised = "planning raised RuntimeError: misbehaving on purpose"
    assert rows["1"]["error"] == f"attempt 1: {raised}; attempt 2: {raised}"
    hung = "ran past its time limit of 5 s (the planning timeout plus grace); its worker was killed"
    assert rows["2"]["error"] == f"attempt 1: {hung}; attempt 2: {hung}"
    died = "its worker process died (exit code 7)"
    assert rows["3"]["error"] == f"attempt 1: {died}; attempt 2: {died}"
    assert result.counts() == {"solved": 2, "no_solution": 0, "error": 3}
    assert again.planned == 0  # errors are complete: a rerun plans nothing


def test_record_writes_a_recording_per_variant_and_counts_for_completeness(
    tmp_path: Path,
) -> None:
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(
        f"task: {TASKS / 'sampled_param.yaml'}\nmax_solutions: 1\ntimeout: 10\n"
        "grid: {goal: [side, bent]}\n",
        encoding="utf-8",
    )
    out = tmp_path / "out"
    first = taskc.batch(sweep, out=out, jobs=1)
    assert first.planned == 2 and not list(out.rglob("plan.rrd"))
    recorded = taskc.batch(sweep, out=out, jobs=1, record=True)  # no recordings yet: plan again
    assert (recorded.planned, recorded.skipped) == (2, 0)
    for i in ("0", "1"):
        data = (out / i / "plan.rrd").read_bytes()
        assert data[:4] == b"RRF2"  # a rerun recording
    assert taskc.batch(sweep, out=out, jobs=1, record=True).planned == 0
