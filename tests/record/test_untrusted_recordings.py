"""``taskc inspect`` on recordings it did not write or damaged ones: an error, no traceback."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from taskc.errors import ConfigError
from taskc.record.inspect_report import inspect_file

from .conftest import Recorded

ROOT = Path(__file__).parents[2]


def taskc(*args: str) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(ROOT), "RERUN_ANALYTICS": "0"}
    return subprocess.run(
        [sys.executable, "-m", "taskc", *args], capture_output=True, text=True, env=env, timeout=120
    )


def other_application(path: Path) -> Path:
    """A recording of another application: time, duration and sequence timelines."""
    import numpy as np
    import rerun as rr

    rec = rr.RecordingStream("other_app")
    rec.save(path)
    rec.set_time("clock", timestamp=np.datetime64(1_797_621_748_594_325_250, "ns"))
    rec.set_time("elapsed", duration=np.timedelta64(5, "ns"))
    rec.set_time("frame", sequence=3)
    rec.log("points", rr.Points3D([[0.0, 0.0, 0.0]]))
    rec.log("stage", rr.TextLog("not json"))
    rec.flush()
    return path


def test_another_applications_recording_is_refused_cleanly(tmp_path):
    path = other_application(tmp_path / "other.rrd")
    with pytest.raises(ConfigError) as error:
        inspect_file(path, None)
    (diagnostic,) = error.value.diagnostics
    assert diagnostic.file == str(path)
    assert diagnostic.message == "not a taskc plan recording: it holds no stage tree"
    result = taskc("inspect", str(path))
    assert result.returncode == 1
    assert result.stderr == f"{path}: error: not a taskc plan recording: it holds no stage tree\n"


def test_a_directory_named_plan_rrd_is_a_clear_error(tmp_path):
    (tmp_path / "plan.rrd").mkdir()
    result = taskc("inspect", str(tmp_path / "plan.rrd"))
    assert (result.returncode, result.stderr) == (
        1,
        f"{tmp_path / 'plan.rrd'}: error: is a directory, not a recording\n",
    )


FUZZ = settings(
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
    derandomize=True,
)


@st.composite
def damaged(draw: st.DrawFn, data: bytes) -> bytes:
    """The recording truncated, with bytes overwritten, or with garbage inserted."""
    kind = draw(st.sampled_from(["truncate", "overwrite", "insert"]))
    at = draw(st.integers(0, len(data) - 1))
    if kind == "truncate":
        return data[:at]
    noise = draw(st.binary(min_size=1, max_size=64))
    if kind == "overwrite":
        return data[:at] + noise + data[at + len(noise) :]
    return data[:at] + noise + data[at:]


def test_damaged_recordings_give_diagnostics_only(recorded: Recorded, tmp_path_factory):
    data = recorded.path.read_bytes()
    folder = tmp_path_factory.mktemp("damaged")

    @FUZZ
    @given(damaged(data), st.sampled_from([None, "place", "nonexistent stage"]))
    def check(content: bytes, stage: str | None) -> None:
        path = folder / "plan.rrd"
        path.write_bytes(content)
        try:
            lines = inspect_file(path, stage)
        except ConfigError as error:
            assert error.diagnostics
            assert all(str(d).startswith(f"{path}: error: ") for d in error.diagnostics)
        else:
            assert all(isinstance(line, str) for line in lines)

    check()


@pytest.mark.parametrize("fraction", [0.1, 0.5, 0.9])
def test_taskc_inspect_on_a_truncated_recording_prints_no_traceback(
    recorded: Recorded, tmp_path, fraction
):
    data = recorded.path.read_bytes()
    path = tmp_path / "plan.rrd"
    path.write_bytes(data[: int(len(data) * fraction)])
    result = taskc("inspect", str(path))
    assert result.returncode in (0, 1), result.stderr
    assert "Traceback" not in result.stderr + result.stdout
