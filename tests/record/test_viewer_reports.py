"""The real viewer, headless, finds a transform path to every entity of a recorded pick_place.

rerun's 3D view reports each entity it cannot place ("No transform path from … to
the view's target frame"); ``rerun.Viewer.get_state()`` returns those reports. The
headless viewer renders through Vulkan, here Mesa's software renderer (lavapipe).
"""

from __future__ import annotations

import ctypes.util
import glob
import os
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from taskc.record.rerun_version import written_by
from taskc.record.web_viewer import free_port

ROOT = Path(__file__).resolve().parents[2]

LAVAPIPE = "/usr/share/vulkan/icd.d/lvp_icd*.json"
NO_RENDERER = (
    "no Vulkan software renderer: the headless viewer needs Mesa's lavapipe and the Vulkan "
    "loader (Debian: apt-get install mesa-vulkan-drivers libvulkan1)"
)
pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(
        not (glob.glob(LAVAPIPE) and ctypes.util.find_library("vulkan")), reason=NO_RENDERER
    ),
]

SETTLE_S = 0.6
"""Time the viewer gets to show a new time before its state is read."""


@pytest.fixture(scope="module")
def pick_place(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """plan.rrd of tasks/pick_place.yaml (two solutions), written by ``taskc plan``."""
    out = tmp_path_factory.mktemp("pick_place")
    command = [sys.executable, "-m", "taskc", "plan", str(ROOT / "tasks/pick_place.yaml")]
    command += ["-n", "2", "--seed", "1", "--out", str(out)]
    result = subprocess.run(command, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    return out / "plan.rrd"


@pytest.fixture(scope="module")
def viewer(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Any]:
    import rerun as rr

    runtime = tmp_path_factory.mktemp("xdg")
    runtime.chmod(0o700)
    saved = os.environ.get("XDG_RUNTIME_DIR")
    os.environ["XDG_RUNTIME_DIR"] = str(runtime)  # the viewer refuses to start without it
    try:
        client = rr.Viewer.spawn(headless=True, port=free_port("127.0.0.1"))
        try:
            yield client
        finally:
            client.quit()
    finally:
        if saved is None:
            os.environ.pop("XDG_RUNTIME_DIR", None)
        else:
            os.environ["XDG_RUNTIME_DIR"] = saved


def reports_at(client: Any, timeline: str, sequence: int) -> list[str]:
    """The 3D view's report summaries with the time cursor at ``timeline`` = ``sequence``."""
    client.set_time(timeline, sequence=sequence, play_state="paused")
    time.sleep(SETTLE_S)
    state = client.get_state()
    (recording,) = [r for r in state.recordings if r.store_id == state.active_recording]
    assert (recording.current_timeline, recording.current_time) == (timeline, sequence)
    views = [v for v in state.views if v.view_class == "3D"]
    assert [v.name for v in views] == ["scene"]
    return [r.summary for r in views[0].reports]


def open_only(client: Any, path: Path) -> dict[str, tuple[int, int]]:
    client.close("all")
    client.open(str(path))
    state = client.get_state()
    (recording,) = [r for r in state.recordings if r.store_id == state.active_recording]
    return {t.name: (int(t.start), int(t.end)) for t in recording.timelines}


def test_no_transform_path_errors_in_a_recorded_pick_place(pick_place: Path, viewer: Any) -> None:
    import rerun as rr

    assert written_by(pick_place) == rr.__version__
    timelines = open_only(viewer, pick_place)
    assert set(timelines) == {"attempt", "solution_1", "solution_2"}
    found: dict[str, list[tuple[str, int]]] = {}
    for timeline, (start, end) in sorted(timelines.items()):
        # The first state after switching to a timeline can lag behind for the objects
        # (their named frames are not placed yet); the ghost and the markers are placed
        # even then.
        first = reports_at(viewer, timeline, end)
        assert not [r for r in first if "ik_ghost" in r or "attempt/markers" in r], first
        steps = 12 if timeline == "attempt" else 4
        for k in range(steps + 1):
            sequence = start + (end - start) * k // steps
            for summary in reports_at(viewer, timeline, sequence):
                found.setdefault(summary, []).append((timeline, sequence))
    assert found == {}
    invalid = [e.message for e in viewer.get_logs() if "invalid transform" in e.message]
    assert invalid == []


def test_the_check_sees_an_entity_without_a_transform_path(tmp_path: Path, viewer: Any) -> None:
    """The same reading flags a marker outside the world frame (what the recorder used to do)."""
    import rerun as rr
    import rerun.blueprint as rrb

    path = tmp_path / "broken.rrd"
    rec = rr.RecordingStream("taskc-test", recording_id="broken")
    view = rrb.Spatial3DView(
        name="scene", origin="/", spatial_information=rrb.SpatialInformation(target_frame="world")
    )
    rec.save(path, default_blueprint=rrb.Blueprint(view))
    rec.log("robot", rr.Points3D([[0, 0, 0]]), rr.CoordinateFrame("world"), static=True)
    rec.send_columns(
        "attempt/markers/0_frame",
        [rr.TimeColumn("attempt", sequence=[0, 1])],
        rr.Points3D.columns(positions=[[0.1, 0, 0], [0.2, 0, 0]]),
    )
    rec.flush()
    rec.disconnect()
    open_only(viewer, path)
    reports = reports_at(viewer, "attempt", 1)
    assert reports == [
        'No transform path from "tf#/attempt/markers/0_frame" to the view\'s target frame '
        '("world").'
    ]
