"""The attacks of issue #11 on ``taskc validate``, each reproduced as described there.

A task file and its folder are untrusted: includes stay inside the root, only
regular files of at most 16 MB are read, every YAML read has the same depth and
alias limits, nothing echoes included values or raw control characters, and no
case ends in a traceback or a hang. Commands that could hang run in a real
subprocess with a generous timeout.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).parents[2]
TESTBOT = REPO / "robots" / "testbot" / "testbot.urdf"
TIMEOUT_S = 30
"""A hang or an alias bomb would run for minutes; every case here takes about a second."""

HEAD = "task: t\nrobot: panda\n"
STAGES = "stages:\n  - current_state: start\n"


def taskc(*args: str | Path, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    """Run ``python -m taskc ARGS`` as a user would, with this checkout's code."""
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")]),
    }
    return subprocess.run(
        [sys.executable, "-m", "taskc", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=TIMEOUT_S,
        cwd=cwd,
        env=env,
        check=False,
    )


def invalid(done: subprocess.CompletedProcess[str]) -> list[str]:
    """The diagnostics of a failed ``validate``: exit 1, no traceback."""
    assert done.returncode == 1, (done.stdout, done.stderr)
    assert "Traceback" not in done.stdout + done.stderr
    return done.stdout.splitlines()


def task_with_include(folder: Path, target: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    task = folder / "task.yaml"
    task.write_text(f"{HEAD}scene: {{include: {target}}}\n{STAGES}")
    return task


def test_include_of_etc_passwd_is_refused_without_reading_it(tmp_path: Path) -> None:
    task = task_with_include(tmp_path, "/etc/passwd")
    assert invalid(taskc("validate", task)) == [
        f"{task}:3:18: error: scene: cannot include '/etc/passwd': it is an absolute path; an "
        f"include is relative to the including file and stays inside the root '{tmp_path}' "
        "(choose another root with --root)"
    ]


def test_include_that_climbs_out_of_the_root_is_refused(tmp_path: Path) -> None:
    (tmp_path / "secret.yaml").write_text("objects: {}\n")
    task = task_with_include(tmp_path / "pr", "../secret.yaml")
    assert invalid(taskc("validate", task)) == [
        f"{task}:3:18: error: scene: cannot include '../secret.yaml': it leaves the root "
        f"'{tmp_path / 'pr'}' (choose another root with --root)"
    ]
    climbing = task_with_include(tmp_path / "pr2", "../../../../../../../../etc/passwd")
    [line] = invalid(taskc("validate", climbing))
    assert "it leaves the root" in line and "root:" not in line


def test_root_option_widens_the_root(tmp_path: Path) -> None:
    (tmp_path / "shared").mkdir()
    (tmp_path / "shared" / "scene.yaml").write_text("objects: {box1: {box: [1, 1, 1]}}\n")
    task = task_with_include(tmp_path / "tasks", "../shared/scene.yaml")
    assert taskc("validate", task).returncode == 1
    done = taskc("validate", "--root", tmp_path, task)
    assert done.returncode == 0, done.stdout + done.stderr
    shown = taskc("show", "--root", tmp_path, task)
    assert shown.returncode == 0 and "start" in shown.stdout
    assert "leaves the root" in taskc("show", task).stderr
    refused = taskc("plan", task, "--no-record", "--out", tmp_path / "out")
    assert refused.returncode == 1 and "leaves the root" in refused.stderr


def test_include_of_dev_zero_is_refused_at_once(tmp_path: Path) -> None:
    task = task_with_include(tmp_path, "/dev/zero")
    [line] = invalid(taskc("validate", task))
    assert line.startswith(f"{task}:3:18: error: scene: cannot include '/dev/zero': it is an ")
    # Even with the whole file system as the root, a device is never read.
    target = "../" * 40 + "dev/zero"
    climbing = task_with_include(tmp_path / "t", target)
    [line] = invalid(taskc("validate", "--root", "/", climbing))
    shown = target[:59] + "…"  # a quoted value is cut to 60 characters
    assert (
        line
        == f"{climbing}:3:18: error: scene: cannot include '{shown}': it is a device, not a file"
    )


def test_include_of_a_fifo_is_refused_without_blocking(tmp_path: Path) -> None:
    os.mkfifo(tmp_path / "pipe.yaml")
    task = task_with_include(tmp_path, "pipe.yaml")
    assert invalid(taskc("validate", task)) == [
        f"{task}:3:18: error: scene: cannot include 'pipe.yaml': it is a FIFO (named pipe), "
        "not a file"
    ]
    [line] = invalid(taskc("validate", tmp_path / "pipe.yaml"))
    assert line.endswith("pipe.yaml' is a FIFO (named pipe), not a file")


def test_include_of_a_directory_is_refused(tmp_path: Path) -> None:
    (tmp_path / "scenes").mkdir()
    task = task_with_include(tmp_path, "scenes")
    assert invalid(taskc("validate", task)) == [
        f"{task}:3:18: error: scene: cannot include 'scenes': it is a directory, not a file"
    ]


def test_symlink_out_of_the_root_is_refused(tmp_path: Path) -> None:
    (tmp_path / "outside.yaml").write_text("objects: {}\n")
    task = task_with_include(tmp_path / "pr", "scene.yaml")
    (tmp_path / "pr" / "scene.yaml").symlink_to(tmp_path / "outside.yaml")
    assert invalid(taskc("validate", task)) == [
        f"{task}:3:18: error: scene: cannot include 'scene.yaml': it is a symlink to a file "
        f"outside the root '{tmp_path / 'pr'}'"
    ]


def test_included_values_are_never_echoed(tmp_path: Path) -> None:
    secret = "wJalrXUtnFEMI/K7MDENG/bPxRfiCYEXAMPLEKEY"
    (tmp_path / "env.yaml").write_text(f"{secret}\n")
    task = tmp_path / "task.yaml"
    task.write_text(f"{HEAD}max_solutions: {{include: env.yaml}}\n{STAGES}")
    assert invalid(taskc("validate", task)) == [
        f"{tmp_path / 'env.yaml'}:1:1: error: max_solutions: expected an integer, got a string "
        "(from an included file)"
    ]


def test_long_values_are_quoted_to_60_characters(tmp_path: Path) -> None:
    task = tmp_path / "task.yaml"
    task.write_text(f"{HEAD}{STAGES}  - noop: m\n    {'k' * 1000}: 1\n")
    [line] = invalid(taskc("validate", task))
    assert f"'{'k' * 59}…'" in line and "k" * 61 not in line


def test_file_over_16_mb_is_refused_quickly(tmp_path: Path) -> None:
    task = tmp_path / "big.yaml"
    with task.open("wb") as stream:
        stream.write((HEAD + STAGES).encode())
        stream.truncate(16 * 1024 * 1024 + 1)
    assert invalid(taskc("validate", task)) == [
        f"{task}: error: '{task}' is too large (16.8 MB; at most 16 MB are read)"
    ]


def test_large_allowed_file_stops_at_the_node_limit(tmp_path: Path) -> None:
    task = tmp_path / "big.yaml"
    items = "".join(f"  - noop: n{i}\n" for i in range(300_000))  # 5 MB, 600,000 nodes
    task.write_text(HEAD + STAGES + items)
    [line] = invalid(taskc("validate", task))
    assert line.startswith(f"{task}:")
    assert line.endswith(": error: document too large (more than 50000 nodes)")


def alias_bomb(levels: int = 9) -> str:
    lines = ["a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]" for i in range(1, levels)]
    return "\n".join(lines) + "\n"


def test_alias_bomb_in_a_task_fails_fast(tmp_path: Path) -> None:
    task = tmp_path / "bomb.yaml"
    task.write_text(HEAD + "x-bomb:\n" + "".join(f"  {ln}\n" for ln in alias_bomb().splitlines()))
    [line] = invalid(taskc("validate", task))
    assert line.startswith(f"{task}:")
    assert line.endswith("document too large (aliases expand too far?)")


def test_alias_bomb_in_a_robot_config_fails_fast(tmp_path: Path) -> None:
    (tmp_path / "bomb.yaml").write_text("name: bomb\nurdf: testbot.urdf\n" + alias_bomb())
    task = tmp_path / "task.yaml"
    task.write_text(f"task: t\nrobot: bomb.yaml\n{STAGES}")
    lines = invalid(taskc("validate", task))
    assert any(
        line.startswith(f"{tmp_path / 'bomb.yaml'}:") and "document too large" in line
        for line in lines
    ), lines


def test_deep_robot_config_is_a_located_error(tmp_path: Path) -> None:
    depth = 10_000
    (tmp_path / "deep.yaml").write_text("name: deep\ngroups: " + "[" * depth + "]" * depth + "\n")
    task = tmp_path / "task.yaml"
    task.write_text(f"task: t\nrobot: deep.yaml\n{STAGES}")
    lines = invalid(taskc("validate", task))
    assert f"{tmp_path / 'deep.yaml'}:2:73: error: nested deeper than 64 levels" in lines, lines
    assert "RecursionError" not in "\n".join(lines)


def test_escape_sequences_are_printed_escaped(tmp_path: Path) -> None:
    task = tmp_path / "task.yaml"
    task.write_text(f'{HEAD}{STAGES}  - noop: m\n    "evil\\e[2J\\rforged": 1\n')
    done = taskc("validate", task)
    [line] = invalid(done)
    assert "\x1b" not in done.stdout + done.stderr and "\r" not in done.stdout
    assert line == (
        f"{task}:6:5: error: stages[1].evil\\x1b[2J\\rforged: unknown key 'evil\\x1b[2J\\rforged'; "
        "valid: cost, direction, forward_properties, marker_ns, timeout"
    )


@pytest.mark.parametrize("command", ["validate", "show"])
def test_escape_sequences_in_names_never_reach_the_terminal(tmp_path: Path, command: str) -> None:
    task = tmp_path / "task.yaml"
    task.write_text(f'task: "t\\e]0;owned\\a"\nrobot: panda\n{STAGES}  - noop: "x\\e[2J\\ny"\n')
    done = taskc(command, task)
    assert done.returncode == 1
    assert "\x1b" not in done.stdout + done.stderr and "\x07" not in done.stdout + done.stderr
    assert (
        f"{task}:5:11: error: stages[1]: stage name 'x\\x1b[2J\\ny' contains a control or "
        "invisible character; use printable characters"
    ) in (done.stdout + done.stderr).splitlines()


def test_robot_config_path_stays_inside_the_root(tmp_path: Path) -> None:
    (tmp_path / "robot.yaml").write_text("name: x\nurdf: missing.urdf\n")
    (tmp_path / "pr").mkdir()
    task = tmp_path / "pr" / "task.yaml"
    task.write_text(f"task: t\nrobot: ../robot.yaml\n{STAGES}")
    assert invalid(taskc("validate", task)) == [
        f"{task}:2:8: error: robot: robot config '../robot.yaml': it leaves the root "
        f"'{tmp_path / 'pr'}' (choose another root with --root)"
    ]
    widened = invalid(taskc("validate", "--root", tmp_path, task))
    assert any(line.startswith(f"{tmp_path / 'robot.yaml'}:") for line in widened), widened
