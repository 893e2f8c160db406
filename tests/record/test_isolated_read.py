"""Recordings from anyone are read in a child process: its crash, memory or hang is an error."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from taskc.errors import ConfigError
from taskc.record.isolated_read import call_isolated
from taskc.record.rrd_reader import read_recording

from . import crashing_readers
from .conftest import Recorded

ROOT = Path(__file__).parents[2]


@pytest.fixture(autouse=True)
def importable_tests(monkeypatch: pytest.MonkeyPatch) -> None:
    """The child imports the readers of ``crashing_readers`` by their module's name."""
    depth = len(crashing_readers.__name__.split("."))
    where = Path(crashing_readers.__file__).parents[depth - 1]
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(where), str(ROOT)]))


def message(error: pytest.ExceptionInfo[ConfigError]) -> tuple[str, str]:
    (diagnostic,) = error.value.diagnostics
    return diagnostic.file, diagnostic.message


def test_the_summary_read_in_the_child_is_the_one_read_here(recorded: Recorded):
    here = read_recording(recorded.path)
    there = call_isolated(read_recording, str(recorded.path))
    assert there == here
    assert there.stages and there.solutions


def test_a_reader_that_needs_more_memory_than_allowed_is_an_error(recorded: Recorded):
    with pytest.raises(ConfigError) as error:
        call_isolated(read_recording, str(recorded.path), allowance=8 << 20)
    assert message(error) == (
        str(recorded.path),
        "cannot read the recording: rerun's reader needs more than the 8 MiB it may use for it; "
        "the file is damaged",
    )


@pytest.fixture
def stub(tmp_path: Path) -> str:
    """A file for the readers of ``crashing_readers`` (they do not read it)."""
    path = tmp_path / "plan.rrd"
    path.write_bytes(b"RRF2")
    return str(path)


def test_a_reader_that_aborts_is_an_error_and_this_process_goes_on(stub: str):
    with pytest.raises(ConfigError) as error:
        call_isolated(crashing_readers.aborting, stub)
    assert message(error) == (
        stub,
        "cannot read the recording: rerun's reader crashed on it (SIGABRT: fatal runtime "
        "error: cannot decode plan.rrd); the file is damaged or not a recording",
    )


def test_a_reader_that_hangs_is_stopped(stub: str):
    with pytest.raises(ConfigError) as error:
        call_isolated(crashing_readers.hanging, stub, timeout_s=2)
    assert message(error) == (stub, "rerun's reader did not finish within 2 s")


def test_what_the_reader_prints_does_not_spoil_its_result(stub: str):
    assert call_isolated(crashing_readers.printing, stub) == len(stub)


def test_taskc_inspect_refuses_a_pipe_without_waiting_on_it(tmp_path):
    fifo = tmp_path / "plan.rrd"
    os.mkfifo(fifo)
    result = subprocess.run(
        [sys.executable, "-m", "taskc", "inspect", str(fifo)],
        capture_output=True,
        text=True,
        timeout=60,
        env={**os.environ, "RERUN_ANALYTICS": "0"},
    )
    assert (result.returncode, result.stdout, result.stderr) == (
        1,
        "",
        f"{fifo}: error: is not a regular file (a device or a pipe), not a recording\n",
    )
