"""``taskc plan`` interrupted by real signals: outputs are atomic, consistent, never lost.

After every interruption each output file is absent, the previous complete one,
or a new complete one that ``taskc check`` / ``taskc inspect`` accept; a new
file never sits beside a stale one of the other kind.
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import pytest

from taskc.check import check_solution_file
from taskc.record.inspect_report import inspect_file
from taskc.record.solution_file import read_solution_file
from tests.cli.test_plan import connect_task

pytestmark = pytest.mark.slow

FIRST_SOLUTION = re.compile(r"\] [1-9]\d* solutions?,")
MAIN = "import sys; from taskc.cli.app import main; sys.argv[0] = 'taskc'; main()"
OUTPUTS = ("solution.json", "plan.rrd")


def start(task: Path, out: Path, *args: str) -> subprocess.Popen[str]:
    return subprocess.Popen(
        [sys.executable, "-c", MAIN, "plan", str(task), "--out", str(out), *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def wait_until(condition: Callable[[], bool], process: subprocess.Popen[str], limit: float) -> None:
    deadline = time.monotonic() + limit
    while not condition():
        assert process.poll() is None, process.communicate()
        assert time.monotonic() < deadline, "the moment never came"
        time.sleep(0.01)


def catches_sigterm(pid: int) -> bool:
    """Whether the process has installed its SIGTERM handler (Linux: /proc/PID/status)."""
    status = Path(f"/proc/{pid}/status").read_text()
    caught = int(
        next(line.split()[1] for line in status.splitlines() if line.startswith("SigCgt")), 16
    )
    return bool(caught & (1 << (signal.SIGTERM - 1)))


def recording_started(out: Path) -> Callable[[], bool]:
    return lambda: any(out.glob(".plan.rrd.*.tmp"))


def finish(process: subprocess.Popen[str]) -> tuple[int, str, str]:
    try:
        stdout, stderr = process.communicate(timeout=300)
    finally:
        if process.poll() is None:
            process.kill()
    return process.returncode, stdout, stderr


def snapshot(out: Path) -> dict[str, bytes | None]:
    return {n: (out / n).read_bytes() if (out / n).is_file() else None for n in OUTPUTS}


def assert_consistent(out: Path, before: dict[str, bytes | None]) -> dict[str, str]:
    """Each output is absent, the previous one, or a new complete one; never new beside old."""
    states: dict[str, str] = {}
    for name in OUTPUTS:
        path = out / name
        if not path.exists():
            states[name] = "absent"
        elif path.read_bytes() == before[name]:
            states[name] = "previous"
        else:
            states[name] = "new"
            if name == "solution.json":
                report = check_solution_file(path)
                assert report.ok, "\n".join(report.lines())
            else:
                assert inspect_file(path)  # a truncated recording raises
    assert sorted(states.values()) != ["new", "previous"], states
    leftovers = [p.name for p in out.iterdir() if p.name not in OUTPUTS]
    assert all(n.startswith((".solution.json.", ".plan.rrd.")) for n in leftovers), leftovers
    return states


@pytest.fixture(scope="module")
def task(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return connect_task(tmp_path_factory.mktemp("task") / "sixty.yaml", 60)


@pytest.fixture
def previous(task: Path, tmp_path: Path) -> tuple[Path, dict[str, bytes | None]]:
    """An output folder holding the complete outputs of an earlier run (seed 1, 2 solutions)."""
    out = tmp_path / "out"
    code, _, stderr = finish(start(task, out, "--seed", "1", "-n", "2"))
    assert code == 0, stderr
    return out, snapshot(out)


def test_sigterm_before_the_first_solution_keeps_the_previous_outputs(
    task: Path, previous: tuple[Path, dict[str, bytes | None]]
) -> None:
    out, before = previous
    process = start(task, out, "-n", "0")
    wait_until(lambda: catches_sigterm(process.pid), process, 120)
    process.send_signal(signal.SIGTERM)
    code, stdout, stderr = finish(process)
    assert code == 143, stderr
    assert "interrupted before the first solution: nothing written" in stderr
    assert f"the previous outputs in {out} are untouched" in stderr
    assert snapshot(out) == before
    assert "wrote" not in stdout


def test_sigterm_while_planning_writes_what_was_found_and_exits_143(
    task: Path, previous: tuple[Path, dict[str, bytes | None]]
) -> None:
    out, before = previous
    process = start(task, out, "-n", "0", "--no-record")
    assert process.stderr is not None
    for line in process.stderr:
        if FIRST_SOLUTION.search(line):
            process.send_signal(signal.SIGTERM)
            break
    code, stdout, stderr = finish(process)
    assert code == 143, stderr
    assert "before it was interrupted" in stdout
    states = assert_consistent(out, before)
    assert states == {"solution.json": "new", "plan.rrd": "absent"}  # --no-record: stale removed
    assert 1 <= len(read_solution_file(out / "solution.json").solutions) < 60


@pytest.mark.parametrize(("signum", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_while_recording_writes_the_solutions_without_a_recording(
    task: Path, previous: tuple[Path, dict[str, bytes | None]], signum: int, code: int
) -> None:
    out, before = previous
    process = start(task, out, "-n", "0")
    wait_until(recording_started(out), process, 300)
    process.send_signal(signum)
    returncode, _stdout, stderr = finish(process)
    assert returncode == code, stderr
    assert "recording interrupted: no plan.rrd written" in stderr
    assert assert_consistent(out, before) == {"solution.json": "new", "plan.rrd": "absent"}
    assert len(read_solution_file(out / "solution.json").solutions) == 60
    assert not list(out.glob(".*.tmp"))


def test_sigkill_while_recording_keeps_the_previous_outputs(
    task: Path, previous: tuple[Path, dict[str, bytes | None]]
) -> None:
    out, before = previous
    process = start(task, out, "-n", "0")
    wait_until(recording_started(out), process, 300)
    process.send_signal(signal.SIGKILL)
    finish(process)
    assert assert_consistent(out, before) == {"solution.json": "previous", "plan.rrd": "previous"}


@pytest.mark.parametrize("delay", [0.5, 1.5, 3.0, 4.5, 6.0])
def test_sigkill_at_any_moment_leaves_consistent_outputs(
    task: Path, previous: tuple[Path, dict[str, bytes | None]], delay: float
) -> None:
    out, before = previous
    process = start(task, out, "-n", "0")
    wait_until(lambda: catches_sigterm(process.pid), process, 120)
    time.sleep(delay)
    process.send_signal(signal.SIGKILL)
    finish(process)
    assert_consistent(out, before)


def test_two_sigints_while_planning_still_write_consistent_outputs(
    task: Path, previous: tuple[Path, dict[str, bytes | None]]
) -> None:
    out, before = previous
    process = start(task, out, "-n", "0")
    assert process.stderr is not None
    for line in process.stderr:
        if FIRST_SOLUTION.search(line):
            process.send_signal(signal.SIGINT)
            time.sleep(0.05)
            process.send_signal(signal.SIGINT)
            break
    code, _, stderr = finish(process)
    assert code == 130, stderr
    states = assert_consistent(out, before)
    assert states["solution.json"] == "new"


def test_a_symlinked_recording_is_replaced_not_written_through(task: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    out.mkdir()
    victim = tmp_path / "victim"
    victim.write_text("precious\n")
    (out / "plan.rrd").symlink_to(os.path.join("..", "victim"))
    (out / "solution.json").symlink_to(os.path.join("..", "victim"))
    code, stdout, stderr = finish(start(task, out, "-n", "1"))
    assert code == 0, stderr
    assert victim.read_text() == "precious\n"
    for name in OUTPUTS:
        assert not (out / name).is_symlink() and (out / name).is_file()
    assert check_solution_file(out / "solution.json").ok
    assert inspect_file(out / "plan.rrd")
    assert f"wrote {out / 'plan.rrd'}" in stdout


def test_a_truncated_recording_is_reported_as_truncated(
    previous: tuple[Path, dict[str, bytes | None]], tmp_path: Path
) -> None:
    _out, before = previous
    recording = before["plan.rrd"]
    assert recording is not None
    cut = tmp_path / "cut.rrd"
    for fraction in (0.5, 0.9, 0.999):
        cut.write_bytes(recording[: int(len(recording) * fraction)])
        done = subprocess.run(
            [sys.executable, "-m", "taskc", "inspect", str(cut)],
            capture_output=True,
            text=True,
            timeout=120,
            check=False,
        )
        assert done.returncode == 1, (fraction, done.stdout)
        assert "truncated recording" in done.stderr or "not a rerun recording" in done.stderr
