"""`taskc plan` end to end on small testbot tasks: exit codes, outputs, seeds, timeouts, Ctrl-C."""

from __future__ import annotations

import io
import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner, Result

from taskc.check import check_solution_file
from taskc.cli.app import app
from taskc.cli.progress import PlannedTask, Progress
from taskc.pipeline.outputs import out_dir_problem, slug
from taskc.record.solution_file import SceneChangeSegment, read_solution_file

TASKS = Path(__file__).parent / "tasks"
TINY = TASKS / "tiny.yaml"
SAMPLED = TASKS / "sampled.yaml"
UNREACHABLE = TASKS / "unreachable.yaml"
INVALID = TASKS / "invalid.yaml"
MAIN = "import sys; from taskc.cli.app import main; sys.argv[0] = 'taskc'; main()"


def plan(*args: str | Path) -> Result:
    return CliRunner().invoke(app, ["plan", *map(str, args)])


def alternatives_task(path: Path, count: int, name: str = "many goals") -> Path:
    """A testbot task: ``count`` joint-space goals as alternatives, one solution each."""
    lines = [
        f"task: {name}",
        "robot: testbot",
        "start: home",
        "planners:",
        "  interpolation: {joint_interpolation: {max_step: 0.05}}",
        "stages:",
        "  - current_state: current state",
        "  - alternatives: goals",
        "    stages:",
    ]
    for i in range(count):
        joint1 = 0.001 * (i + 1)
        lines += [
            f"      - move_to: goal {i}",
            "        group: arm",
            "        planner: interpolation",
            f"        goal: {{joints: {{joint1: {joint1:.4f}, joint2: 0.3}}}}",
        ]
    path.write_text("\n".join(lines) + "\n")
    return path


def connect_task(path: Path, count: int) -> Path:
    """A testbot task: OMPL connects the start to each of ``count`` goal states, one at a time."""
    lines = [
        "task: slow search",
        "robot: testbot",
        "start: home",
        "planners:",
        "  sampling: {ompl: RRTConnect}",
        "stages:",
        "  - current_state: current state",
        "  - connect: move",
        "    planners: {arm: sampling}",
        "  - alternatives: goals",
        "    stages:",
    ]
    for i in range(count):
        joint1 = 0.002 * (i + 1)
        lines += [
            f"      - fixed_state: goal {i}",
            f"        state: {{joints: {{joint1: {joint1:.4f}, joint2: 0.3}}}}",
        ]
    path.write_text("\n".join(lines) + "\n")
    return path


def without_timing(path: Path) -> dict:
    data = json.loads(path.read_text())
    data["statistics"]["planning_time_s"] = 0.0
    for stage in data["statistics"]["stages"]:
        stage["time_s"] = 0.0
    return data


# ---------------------------------------------------------------- invalid input


def test_invalid_file_exits_1_with_every_diagnostic(tmp_path: Path) -> None:
    out = tmp_path / "out"
    result = plan(INVALID, "--out", out)
    assert result.exit_code == 1, result.output
    assert f"{INVALID}:10:12: error: stages[1].group: unknown group 'armm'" in result.stderr
    assert "stages[1].goal: unknown named state 'bentt' (did you mean 'bent'?)" in result.stderr
    assert "2 errors: nothing planned" in result.stderr
    assert result.stdout == ""
    assert not out.exists()


def test_missing_file_exits_1(tmp_path: Path) -> None:
    result = plan(tmp_path / "nope.yaml")
    assert result.exit_code == 1
    assert "nope.yaml" in result.stderr


@pytest.mark.parametrize("under_file", [True, False])
def test_unwritable_out_is_a_clear_error_before_planning(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, under_file: bool
) -> None:
    def no_planning(*args: object, **kwargs: object) -> None:
        raise AssertionError("compiled although --out is unusable")

    monkeypatch.setattr("taskc.compiler.build.compile_task", no_planning)
    blocker = tmp_path / "a-file"
    blocker.write_text("not a directory\n")
    out = blocker / "out" if under_file else blocker
    result = plan(TINY, "--out", out)
    assert result.exit_code == 1, result.output
    assert result.stderr.startswith("error: --out: ")
    assert str(blocker) in result.stderr and "nothing planned" in result.stderr
    assert result.stdout == ""


def test_out_dir_problem(tmp_path: Path) -> None:
    assert out_dir_problem(tmp_path / "new" / "deep") is None
    assert (tmp_path / "new" / "deep").is_dir()
    assert list((tmp_path / "new" / "deep").iterdir()) == []  # the probe is gone
    (tmp_path / "f").write_text("")
    assert out_dir_problem(tmp_path / "f") == f"'{tmp_path / 'f'}' exists and is not a directory"
    problem = out_dir_problem(tmp_path / "f" / "x")
    assert problem is not None and problem.startswith(f"cannot create '{tmp_path / 'f' / 'x'}'")


def test_slug() -> None:
    assert slug("Pick and Place") == "pick-and-place"
    assert slug("tiny move") == "tiny-move"
    assert slug("a/b: c") == "a-b-c"
    assert slug("///") == "task"


# ---------------------------------------------------------------- solved runs


def test_tiny_task_solves_and_the_check_accepts_it(tmp_path: Path) -> None:
    result = plan(TINY, "--no-record", "--out", tmp_path)
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert lines[0].split() == ["stage", "✓", "✗", "time"]
    assert lines[1].split()[:4] == ["tiny", "move", "1", "0"]
    assert any(line.split()[:3] == ["bend", "1", "0"] for line in lines)
    assert "1 solution in " in result.stdout
    assert f"wrote {tmp_path / 'solution.json'}" in result.stdout
    document = read_solution_file(tmp_path / "solution.json")
    assert document.task == "tiny move" and document.seed == 0
    stages = [s.stage for s in document.solutions[0].segments]
    assert stages == ["bend", "allow box", "turn"]
    report = check_solution_file(tmp_path / "solution.json")
    assert report.ok, "\n".join(report.lines())
    assert not (tmp_path / "plan.rrd").exists()


def test_scene_edits_of_real_stages_become_scene_changes(tmp_path: Path) -> None:
    result = plan(TASKS / "attach.yaml", "--no-record", "--out", tmp_path)
    assert result.exit_code == 0, result.output
    document = read_solution_file(tmp_path / "solution.json")
    found = [
        (s.stage, s.scene_change.kind if isinstance(s, SceneChangeSegment) else "motion")
        for s in document.solutions[0].segments
    ]
    assert found == [
        ("grasp box", "attach"),
        ("grasp box", "allow_collisions"),
        ("bend", "motion"),
        ("release box", "detach"),
        ("release box", "forbid_collisions"),
        ("tidy up", "remove_object"),
        ("turn", "motion"),
    ]
    attach = document.solutions[0].segments[0]
    assert isinstance(attach, SceneChangeSegment)
    assert attach.scene_change.link == "flange" and attach.scene_change.pose is not None
    report = check_solution_file(tmp_path / "solution.json")
    assert report.ok, "\n".join(report.lines())


def test_default_out_is_taskc_out_task_slug(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    result = plan(TINY, "--no-record")
    assert result.exit_code == 0, result.output
    assert (tmp_path / "taskc-out" / "tiny-move" / "solution.json").is_file()


def test_recording_is_written_beside_the_solution(tmp_path: Path) -> None:
    pytest.importorskip("rerun")
    result = plan(TINY, "--out", tmp_path)
    assert result.exit_code == 0, result.output
    assert (tmp_path / "plan.rrd").stat().st_size > 0
    assert f"wrote {tmp_path / 'plan.rrd'}" in result.stdout


def test_view_opens_the_viewer_on_the_recording(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    pytest.importorskip("rerun")
    opened: list[tuple[str, Path]] = []

    def spawn(binary: str, file: Path) -> int:
        opened.append((binary, file))
        return 0

    monkeypatch.setattr("taskc.cli.cmd_view.rerun_binary", lambda: "rerun-viewer")
    monkeypatch.setattr("taskc.cli.cmd_view.spawn_viewer", spawn)
    result = plan(TINY, "--view", "--out", tmp_path)
    assert result.exit_code == 0, result.output
    assert opened == [("rerun-viewer", tmp_path / "plan.rrd")]


def test_view_without_a_recording_is_a_note(tmp_path: Path) -> None:
    result = plan(TINY, "--view", "--no-record", "--out", tmp_path)
    assert result.exit_code == 0, result.output
    assert "--view needs the recording" in result.stderr


def test_no_record_removes_a_stale_recording(tmp_path: Path) -> None:
    (tmp_path / "plan.rrd").write_bytes(b"old")
    result = plan(TINY, "--no-record", "--out", tmp_path)
    assert result.exit_code == 0, result.output
    assert not (tmp_path / "plan.rrd").exists()
    assert "removed" in result.stderr


def test_no_record_never_imports_rerun(tmp_path: Path) -> None:
    code = (
        "import sys\n"
        "from taskc.cli.app import app\n"
        "try:\n"
        f"    app(['plan', {str(TINY)!r}, '--no-record', '--out', {str(tmp_path)!r}])\n"
        "except SystemExit as e:\n"
        "    assert e.code == 0, e.code\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] in ('rerun', 'rerun_bindings')))\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=300, check=False
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().splitlines()[-1] == "[]"
    assert (tmp_path / "solution.json").is_file()
    assert list(tmp_path.glob("*.rrd")) == []


def test_importing_the_command_is_light() -> None:
    code = (
        "import sys, taskc.cli.cmd_plan, taskc.cli.progress\n"
        "heavy = ('pinocchio', 'toppra', 'rerun', 'ompl', 'coal', 'numpy')\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] in heavy))\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True
    )
    assert done.stdout.strip() == "[]"


def test_max_solutions_limits_the_search(tmp_path: Path) -> None:
    task = alternatives_task(tmp_path / "five.yaml", 5)
    result = plan(task, "--no-record", "--max-solutions", "2", "--out", tmp_path / "out")
    assert result.exit_code == 0, result.output
    document = read_solution_file(tmp_path / "out" / "solution.json")
    assert len(document.solutions) == 2
    costs = [s.cost for s in document.solutions]
    assert costs == sorted(costs)


def test_same_seed_same_solution_file_apart_from_timing(tmp_path: Path) -> None:
    files = []
    for run in ("a", "b"):
        result = plan(SAMPLED, "--no-record", "--seed", "7", "--out", tmp_path / run)
        assert result.exit_code == 0, result.output
        files.append(tmp_path / run / "solution.json")
    assert without_timing(files[0]) == without_timing(files[1])
    heads = [f.read_text().split('"statistics"')[0] for f in files]
    assert heads[0] == heads[1]  # byte-identical up to the timing fields
    assert json.loads(files[0].read_text())["seed"] == 7


# ---------------------------------------------------------------- no solution


def test_unreachable_goal_exits_3_naming_the_failing_stage(tmp_path: Path) -> None:
    result = plan(UNREACHABLE, "--no-record", "--out", tmp_path)
    assert result.exit_code == 3, result.output
    assert "no solution (failed)" in result.stdout
    assert "Failing stage:" in result.stdout
    explanation = result.stdout.split("Failing stage:")[1]
    assert "out of reach/reach far goal (0/1): " in explanation
    assert "IK failed" in explanation
    reach = next(line for line in result.stdout.splitlines() if "reach far goal" in line)
    assert reach.split()[3:5] == ["0", "1"] and reach.endswith("◀")
    document = read_solution_file(tmp_path / "solution.json")
    assert document.solutions == []
    assert document.statistics is not None
    stats = {s.path: (s.solutions, s.failures) for s in document.statistics.stages}
    assert stats["reach far goal"] == (0, 1)


def test_tiny_timeout_exits_quickly(tmp_path: Path) -> None:
    task = alternatives_task(tmp_path / "many.yaml", 40)
    started = time.perf_counter()
    result = plan(task, "--no-record", "--timeout", "0.01", "--out", tmp_path / "out")
    elapsed = time.perf_counter() - started
    assert result.exit_code in (0, 3), result.output
    document = read_solution_file(tmp_path / "out" / "solution.json")
    assert document.statistics is not None
    assert document.statistics.planning_time_s < 2.0
    assert elapsed < 30.0
    if result.exit_code == 3:
        assert "no solution (timed out)" in result.stdout


# ---------------------------------------------------------------- Ctrl-C


@pytest.mark.slow
def test_sigint_exits_130_and_keeps_the_solutions_so_far(tmp_path: Path) -> None:
    task = connect_task(tmp_path / "slow.yaml", 1000)  # about 15 s of planning
    out = tmp_path / "out"
    process = subprocess.Popen(
        [sys.executable, "-c", MAIN, "plan", str(task), "--no-record", "--out", str(out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert process.stderr is not None
    seen: list[str] = []
    try:
        for line in process.stderr:
            seen.append(line)
            found = re.search(r"\] (\d+) solutions?,", line)
            if found and int(found.group(1)) >= 1:
                process.send_signal(signal.SIGINT)
                break
        stdout, stderr = process.communicate(timeout=120)
    finally:
        if process.poll() is None:
            process.kill()
    assert process.returncode == 130, "".join(seen) + stderr
    assert "interrupted" in stderr
    document = read_solution_file(out / "solution.json")
    assert 1 <= len(document.solutions) < 1000
    report = check_solution_file(out / "solution.json", 0)
    assert report.ok, "\n".join(report.lines())
    assert "before it was interrupted" in stdout and "wrote" in stdout


class _InterruptAfterFirstSolution(Progress):
    """A progress report that presses Ctrl-C (SIGINT to this process) at the first solution."""

    def __init__(self) -> None:
        super().__init__(io.StringIO(), 0.0)
        self.sent = False

    def update(self, task: PlannedTask, elapsed_s: float) -> None:
        if task.num_solutions and not self.sent:
            self.sent = True
            os.kill(os.getpid(), signal.SIGINT)


def test_sigint_in_process_preempts_and_writes_what_was_found(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(
        "taskc.cli.progress.make_progress", lambda *a, **k: _InterruptAfterFirstSolution()
    )
    task = connect_task(tmp_path / "twenty.yaml", 20)
    result = plan(task, "--no-record", "--out", tmp_path / "out")
    assert result.exit_code == 130, result.output
    assert "interrupted: stopping after the current step" in result.stderr
    document = read_solution_file(tmp_path / "out" / "solution.json")
    assert 1 <= len(document.solutions) < 20
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # restored


@pytest.mark.parametrize("name", ["plan.rrd", "solution.json"])
def test_an_output_that_is_a_directory_is_refused_before_planning(tmp_path: Path, name: str):
    (tmp_path / name).mkdir()
    result = plan(TINY, "--out", tmp_path)
    assert result.exit_code == 1, result.output
    assert result.stderr == (
        f"error: --out: '{tmp_path / name}' is a directory; remove it or choose another --out; "
        "nothing planned\n"
    )
    assert (tmp_path / name).is_dir()
