"""The recording names the rerun-sdk that wrote it; taskc's rerun calls are not deprecated."""

from __future__ import annotations

import os
import subprocess
import sys
import warnings
from pathlib import Path

import rerun as rr

import taskc
from taskc.record.rerun_recorder import record_plan
from taskc.record.rerun_version import PROPERTY, RERUN_KEY, TASKC_KEY, version_warning, written_by
from taskc.record.rrd_reader import read_recording
from taskc.robot import RobotModel

from .conftest import Recorded
from .record_task import build_task


def test_the_recording_names_its_writer(recorded: Recorded) -> None:
    assert written_by(recorded.path) == rr.__version__
    assert version_warning(recorded.path) == ""
    assert "/__properties/taskc" in read_recording(recorded.path).entity_paths


def test_recording_raises_no_deprecation_warning_from_taskc(
    panda: RobotModel, tmp_path: Path
) -> None:
    task, scene = build_task(panda)
    assert task.plan()
    with warnings.catch_warnings():
        # Deprecations of rerun's API are attributed to the caller: taskc's modules.
        warnings.filterwarnings("error", category=DeprecationWarning, module="taskc")
        record_plan(tmp_path / "plan.rrd", robot=panda, start_scene=scene, task=task)


def older_recording(path: Path, version: str) -> None:
    rec = rr.RecordingStream("taskc", recording_id="older")
    rec.save(path)
    rec.send_property(PROPERTY, rr.AnyValues(**{RERUN_KEY: version, TASKC_KEY: taskc.__version__}))
    rec.log("task", rr.TextDocument("an older recording"), static=True)
    rec.flush()
    rec.disconnect()


def test_view_warns_about_a_recording_of_another_rerun(tmp_path: Path) -> None:
    path = tmp_path / "older.rrd"
    older_recording(path, "0.45.2")
    expected = (
        f"{path} was written by rerun-sdk 0.45.2 but the viewer is {rr.__version__}: a "
        "recording is read by the viewer of its own minor version "
        "(pip install 'rerun-sdk==0.45.2', or plan again)"
    )
    assert version_warning(path) == expected
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    result = subprocess.run(
        [sys.executable, "-m", "taskc", "view", str(path)],
        capture_output=True,
        text=True,
        env=env,
        timeout=60,
    )
    assert result.returncode == 1
    lines = result.stderr.splitlines()
    assert lines[0] == f"warning: {expected}"
    assert lines[1].startswith("error: no display to open the viewer on")
    older_recording(path, rr.__version__)
    assert version_warning(path) == ""
