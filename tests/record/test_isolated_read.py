"""Recordings from anyone are read in a child process: its crash, memory or hang is an error."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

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


@pytest.fixture
def stub(tmp_path: Path) -> str:
    """A file for the readers of ``crashing_readers`` (they do not read it)."""
    path = tmp_path / "plan.rrd"
    path.write_bytes(b"RRF2")
    return str(path)


def failure(reader: Callable[[str], object], file: str, **limits: Any) -> tuple[str, str]:
    """The file and message of the one diagnostic ``call_isolated(reader, file)`` raises."""
    with pytest.raises(ConfigError) as error:
        call_isolated(reader, file, **limits)
    (diagnostic,) = error.value.diagnostics
    return diagnostic.file, diagnostic.message


def test_the_summary_read_in_the_child_is_the_one_read_here(recorded: Recorded):
    here = read_recording(recorded.path)
    there = call_isolated(read_recording, str(recorded.path))
    assert there == here
    assert there.stages and there.solutions


def test_rerun_reading_with_too_little_memory_is_an_error_naming_the_file(recorded: Recorded):
    # How rerun's reader fails depends on where its first refused allocation is (its
    # threads, its buffers): only that it is an error about this file is certain.
    file, text = failure(read_recording, str(recorded.path), allowance=8 << 20)
    assert file == str(recorded.path)
    assert text.startswith("cannot read the recording: ")


def test_a_reader_that_needs_more_memory_than_allowed_is_an_error(stub: str):
    assert failure(crashing_readers.greedy, stub, allowance=64 << 20) == (
        stub,
        "cannot read the recording: rerun's reader needs more than the 64 MiB it may use for it; "
        "the file is damaged",
    )


def test_a_reader_that_aborts_is_an_error_and_this_process_goes_on(stub: str):
    assert failure(crashing_readers.aborting, stub) == (
        stub,
        "cannot read the recording: rerun's reader crashed on it (SIGABRT: fatal runtime "
        "error: cannot decode plan.rrd); the file is damaged or not a recording",
    )


def test_a_reader_that_hangs_is_stopped(stub: str):
    assert failure(crashing_readers.hanging, stub, timeout_s=2) == (
        stub,
        "rerun's reader did not finish within 2 s",
    )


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
