"""`taskc export`: each format read back equals the solution; times increase; bad input is clear."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from taskc.export.csv_table import read_csv
from taskc.export.npz_arrays import read_npz
from taskc.export.ros2 import read_ros2
from taskc.record.solution_file import SolutionDocument, TrajectorySegment
from taskc.robot.loader import bundled_robots

from .conftest import taskc

EXACT = 1e-9


def motions(document: SolutionDocument, k: int) -> list[tuple[int, TrajectorySegment]]:
    return [
        (i, s)
        for i, s in enumerate(document.solutions[k].segments)
        if isinstance(s, TrajectorySegment)
    ]


def full_waypoints(document: SolutionDocument, k: int) -> tuple[np.ndarray, np.ndarray]:
    """Absolute times and full states of every waypoint, built here from the file alone."""
    names = document.joint_names
    state = np.array(document.start.positions)
    clock, times, states = 0.0, [], []
    for _, segment in motions(document, k):
        cols = [names.index(n) for n in segment.joint_names]
        for point in segment.points:
            state = state.copy()
            state[cols] = point.positions
            times.append(clock + point.t)
            states.append(state)
        clock += segment.points[-1].t
    return np.array(times), np.array(states)


@pytest.mark.slow
def test_ros2_round_trip(planned: Path, document: SolutionDocument, tmp_path: Path) -> None:
    out = tmp_path / "ros2"
    result = taskc("export", planned, "--format", "ros2", "--solution", "1", "--out", out)
    assert result.returncode == 0, result.stderr
    export = read_ros2(out)
    expected = motions(document, 1)
    assert len(export.motions) == len(expected)
    for (_, segment), motion in zip(expected, export.motions, strict=True):
        assert motion.joint_names == tuple(segment.joint_names)
        assert np.abs(motion.positions - segment.positions()).max() <= EXACT
        assert np.abs(motion.velocities - segment.velocities()).max() <= EXACT
        assert np.abs(motion.accelerations - segment.accelerations()).max() <= EXACT
        assert np.abs(motion.times - segment.times()).max() <= 0.5e-9  # rounded to 1 ns
        assert np.all(np.diff(motion.times) > 0)
    # The sequence lists every segment in order: motions by file, scene changes as events.
    steps = export.sequence["steps"]
    segments = document.solutions[1].segments
    assert [s["stage"] for s in steps] == [s.stage for s in segments]
    events = [s["event"] for s in steps]
    assert "attach" in events and "detach" in events and "allow_collisions" in events
    # The hand's motions are gripper events: closing before the attach, opening before the detach.
    grippers = [s for s in steps if s["event"] == "gripper"]
    assert [s["stage"] for s in grippers] == [
        "open hand",
        "pick object/close hand",
        "place object/open hand",
    ]
    assert all(
        s["end_effector"] == "hand" and s["joint_names"] == ["panda_finger_joint1"]
        for s in grippers
    )
    assert steps.index(grippers[1]) < events.index("attach")
    assert steps.index(grippers[2]) < events.index("detach")
    assert all(s["event"] == "motion" for s in steps if "file" in s and s not in grippers)
    assert events.index("attach") < events.index("detach")
    attach = steps[events.index("attach")]
    change = segments[events.index("attach")].scene_change
    assert attach["attach"] == change.attach == "object" and attach["link"] == change.link
    times = [s["time"] for s in steps]
    assert times == sorted(times)
    assert export.sequence["solution"] == 1
    assert (out / steps[0]["file"]).is_file()


@pytest.mark.slow
def test_npz_round_trip(planned: Path, document: SolutionDocument, tmp_path: Path) -> None:
    out = tmp_path / "plan.npz"
    result = taskc("export", planned, "--format", "npz", "--out", out)
    assert result.returncode == 0, result.stderr
    arrays = read_npz(out)
    assert list(arrays["joint_names"]) == document.joint_names
    for index, segment in motions(document, 0):
        key = f"segment_{index}"
        assert list(arrays[f"{key}/joint_names"]) == segment.joint_names
        assert np.abs(arrays[f"{key}/positions"] - segment.positions()).max() <= EXACT
        assert np.abs(arrays[f"{key}/t"] - segment.times()).max() <= EXACT
        assert np.all(np.diff(arrays[f"{key}/t"]) > 0)
    assert list(arrays["motion_segments"]) == [i for i, _ in motions(document, 0)]
    # The whole solution: every waypoint's full state at its time (a join's time once).
    times, states = full_waypoints(document, 0)
    t = arrays["t"]
    assert np.all(np.diff(t) > 0)
    assert t[-1] == pytest.approx(document.solutions[0].duration_s, abs=1e-9)
    for time, state in zip(times, states, strict=True):
        row = int(np.argmin(np.abs(t - time)))
        assert abs(t[row] - time) <= EXACT
        assert np.abs(arrays["positions"][row] - state).max() <= 1e-6  # joins agree to 1e-6


def hermite_bound(document: SolutionDocument, rate: float) -> np.ndarray:
    """docs/export.md's bound A·h²/8, A from the cubic Hermite ends (computed independently)."""
    names = document.joint_names
    worst = np.zeros(len(names))
    for _, segment in motions(document, 0):
        cols = [names.index(n) for n in segment.joint_names]
        t, q, v = segment.times(), segment.positions(), segment.velocities()
        for i in range(len(t) - 1):
            h = t[i + 1] - t[i]
            dq = q[i + 1] - q[i]
            a0 = (6 * dq - (4 * v[i] + 2 * v[i + 1]) * h) / h**2
            a1 = (-6 * dq + (2 * v[i] + 4 * v[i + 1]) * h) / h**2
            worst[cols] = np.maximum(worst[cols], np.maximum(abs(a0), abs(a1)))
    return worst / (8 * rate**2)


@pytest.mark.slow
@pytest.mark.parametrize("rate", [50.0, 250.0])
def test_csv_round_trip(
    planned: Path, document: SolutionDocument, tmp_path: Path, rate: float
) -> None:
    out = tmp_path / "plan.csv"
    result = taskc("export", planned, "--format", "csv", "--rate", str(rate), "--out", out)
    assert result.returncode == 0, result.stderr
    table = read_csv(out)
    assert list(table.joint_names) == document.joint_names
    assert np.all(np.diff(table.times) > 0)
    duration = document.solutions[0].duration_s
    assert table.times[0] == 0.0 and table.times[-1] == pytest.approx(duration, abs=1e-9)
    steps = np.diff(table.times)
    assert np.abs(steps[:-1] - 1 / rate).max() < 1e-9 and steps[-1] <= 1 / rate + 1e-9
    assert len(table.times) == int(np.ceil(duration * rate - 1e-9)) + 1
    # Every waypoint of the solution, read back by linear interpolation between rows.
    times, states = full_waypoints(document, 0)
    error = np.abs(table.at(times) - states).max(axis=0)
    bound = hermite_bound(document, rate)
    assert np.all(error <= bound + 1e-6), (error, bound)
    # The start and end states are rows.
    assert np.abs(table.positions[0] - states[0]).max() <= EXACT
    assert np.abs(table.positions[-1] - states[-1]).max() <= EXACT
    assert "linear interpolation between rows is within" in result.stdout


@pytest.mark.slow
@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["--format", "csv", "--solution", "99"],
            "error: there is no solution 99: the file has 2 solutions (0 to 1)",
        ),
        (
            ["--format", "npz", "--rate", "10"],
            "error: --rate applies to --format csv only (not npz)",
        ),
        (
            ["--format", "csv", "--rate", "0"],
            "error: --rate must be a positive number of samples per second, got 0.0",
        ),
        (["--format", "xml"], "'xml' is not one of 'ros2', 'csv', 'npz'"),
    ],
)
def test_bad_arguments(planned: Path, tmp_path: Path, args: list[str], message: str) -> None:
    result = taskc("export", planned, *args, "--out", tmp_path / "x")
    assert result.returncode != 0
    assert message in re.sub(r"[│\s]+", " ", result.stderr)  # typer may box usage errors
    assert "Traceback" not in result.stderr
    assert not (tmp_path / "x").exists()


def test_unreadable_files(tmp_path: Path) -> None:
    missing = tmp_path / "missing.json"
    result = taskc("export", missing, "--format", "csv", "--out", tmp_path / "x.csv")
    assert result.returncode == 1
    assert result.stderr.strip() == f"{missing}: error: file not found"
    broken = tmp_path / "broken.json"
    broken.write_text('{"format": "taskc.solution/1",\n "task": }\n')
    result = taskc("export", broken, "--format", "ros2", "--out", tmp_path / "r")
    assert result.returncode == 1
    assert f"{broken}:2:10: error: invalid JSON" in result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.slow
def test_bad_output_paths(planned: Path, tmp_path: Path) -> None:
    result = taskc("export", planned, "--format", "csv", "--out", tmp_path / "no" / "x.csv")
    assert result.returncode == 1
    assert f"error: {tmp_path / 'no' / 'x.csv'}: the folder {tmp_path / 'no'} does not exist" in (
        result.stderr
    )
    (tmp_path / "file").write_text("")
    result = taskc("export", planned, "--format", "ros2", "--out", tmp_path / "file")
    assert result.returncode == 1
    assert "is a file; --format ros2 writes a folder" in result.stderr


@pytest.mark.slow
def test_ros2_without_the_robot_marks_no_gripper(planned: Path, tmp_path: Path) -> None:
    data = json.loads(planned.read_text())
    data["robot"] = {"name": "nobot"}
    source = tmp_path / "solution.json"
    source.write_text(json.dumps(data))
    result = taskc("export", source, "--format", "ros2", "--out", tmp_path / "ros2")
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines()[0] == (
        "note: gripper motions are not marked (robot not loaded: robot.name: 'nobot' is not a "
        f"bundled robot ({', '.join(bundled_robots())}); give robot.config)"
    )
    events = {s["event"] for s in read_ros2(tmp_path / "ros2").sequence["steps"]}
    assert "gripper" not in events and "motion" in events
