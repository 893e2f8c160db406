"""A robot config a task names by path is untrusted: its files stay in the root, meshes load.

The config (from a pull request) names its URDF, SRDF, joint limits and, in the
URDF, mesh files; ``taskc validate`` must neither read nor print a file outside
the root through them, and a mesh that is missing or no mesh is an error at the
URDF line that names it, as ``plan`` would fail on it.
"""

from __future__ import annotations

import os
import shutil
import struct
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).parents[2]
TESTBOT = ROOT / "robots" / "testbot"
CONFIG = (ROOT / "robots" / "testbot.yaml").read_text()
TASK = "task: t\nrobot: robot/testbot.yaml\nstages:\n  - current_state: start\n"
VISUAL = '<geometry><cylinder radius="0.04" length="0.2"/></geometry>\n    </visual>'


def _stl(triangles: int = 1) -> bytes:
    return b"\0" * 80 + struct.pack("<I", triangles) + b"\0" * (50 * triangles)


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    """A task folder ``ci/`` holding the task and a copy of testbot in ``ci/robot/``."""
    ci = tmp_path / "ci"
    (ci / "robot" / "testbot").mkdir(parents=True)
    shutil.copy(TESTBOT / "testbot.urdf", ci / "robot" / "testbot" / "testbot.urdf")
    (ci / "robot" / "testbot.yaml").write_text(CONFIG)
    (ci / "task.yaml").write_text(TASK)
    return ci


def _validate(folder: Path, *args: str) -> subprocess.CompletedProcess[str]:
    env = {
        **os.environ,
        "PYTHONPATH": str(ROOT),
        "TASKC_CACHE_DIR": str(folder.parent / "cache"),
    }
    return subprocess.run(
        [sys.executable, "-m", "taskc", "validate", *args, "task.yaml"],
        cwd=folder,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )


def _config(folder: Path, old: str, new: str) -> None:
    path = folder / "robot" / "testbot.yaml"
    path.write_text(path.read_text().replace(old, new))


def test_the_copy_is_valid(folder: Path) -> None:
    result = _validate(folder)
    assert result.returncode == 0, result.stdout + result.stderr


@pytest.mark.parametrize(
    ("urdf", "why"),
    [
        (
            "/etc/passwd",
            "it is an absolute path; an include is relative to the including file and stays "
            "inside the root",
        ),
        ("../../x.urdf", "it leaves the root"),
    ],
)
def test_a_urdf_outside_the_root_is_refused_unread(folder: Path, urdf: str, why: str) -> None:
    (folder.parent.parent / "x.urdf").write_text('<robot name="secret"><link name="pw"/></robot>')
    _config(folder, "urdf: testbot/testbot.urdf", f"urdf: {urdf}")
    result = _validate(folder)
    assert result.returncode == 1
    [line] = result.stdout.splitlines()
    config = folder.resolve() / "robot" / "testbot.yaml"
    assert line.startswith(f"{config}:4:1: error: urdf: URDF file '{urdf}': {why} '")
    assert "root:" not in result.stdout + result.stderr  # nothing of /etc/passwd
    assert "secret" not in result.stdout + result.stderr and "pw" not in result.stdout


def test_srdf_and_joint_limits_outside_the_root_are_refused(folder: Path) -> None:
    (folder.parent / "x.srdf").write_text('<robot name="secret"/>')
    _config(folder, "urdf: testbot/testbot.urdf", "urdf: testbot/testbot.urdf\nsrdf: ../../x.srdf")
    result = _validate(folder)
    assert result.returncode == 1
    [line] = result.stdout.splitlines()
    assert ":5:1: error: srdf: SRDF file '../../x.srdf': it leaves the root '" in line


def test_a_urdf_symlinked_out_of_the_root_is_refused(folder: Path) -> None:
    outside = folder.parent / "outside.urdf"
    shutil.copy(TESTBOT / "testbot.urdf", outside)
    (folder / "robot" / "link.urdf").symlink_to(outside)
    _config(folder, "urdf: testbot/testbot.urdf", "urdf: link.urdf")
    result = _validate(folder)
    assert result.returncode == 1
    assert "error: urdf: URDF file 'link.urdf': it " in result.stdout


def test_a_bundled_robot_is_not_confined(folder: Path) -> None:
    (folder / "task.yaml").write_text(TASK.replace("robot/testbot.yaml", "testbot"))
    result = _validate(folder)
    assert result.returncode == 0, result.stdout + result.stderr


def _with_mesh(folder: Path, filename: str) -> Path:
    urdf = folder / "robot" / "testbot" / "testbot.urdf"
    text = urdf.read_text()
    mesh = f'<geometry><mesh filename="{filename}"/></geometry>\n    </visual>'
    urdf.write_text(text.replace(VISUAL, mesh, 1))
    return urdf


def _mesh_line(urdf: Path, filename: str) -> tuple[int, int]:
    for number, line in enumerate(urdf.read_text().splitlines(), 1):
        if filename in line:
            return number, line.index(filename) + 1
    raise AssertionError(filename)


def test_robot_meshes_must_exist_and_load(folder: Path) -> None:
    urdf = _with_mesh(folder, "meshes/link.stl")
    (folder / "robot" / "testbot" / "meshes").mkdir()
    mesh = folder / "robot" / "testbot" / "meshes" / "link.stl"
    mesh.write_bytes(_stl())
    result = _validate(folder)
    assert result.returncode == 0, result.stdout + result.stderr
    mesh.write_text("not a mesh at all")  # changed after the names were cached
    result = _validate(folder)
    assert result.returncode == 1
    line, column = _mesh_line(urdf, "meshes/link.stl")
    assert result.stdout.splitlines() == [
        f"{urdf.resolve()}:{line}:{column}: error: link 'link1': mesh file "
        f"'{mesh.resolve()}' is not an STL file (neither binary STL with a matching triangle "
        "count nor ASCII STL)"
    ]
    mesh.unlink()
    result = _validate(folder)
    assert result.returncode == 1
    [message] = result.stdout.splitlines()
    assert message.startswith(
        f"{urdf.resolve()}:{line}:{column}: error: link 'link1': mesh file not found: "
        "'meshes/link.stl'"
    )


def test_a_robot_mesh_outside_the_root_is_refused(folder: Path) -> None:
    urdf = _with_mesh(folder, "file:///etc/passwd")
    result = _validate(folder)
    assert result.returncode == 1
    line, column = _mesh_line(urdf, "file:///etc/passwd")
    assert result.stdout.splitlines() == [
        f"{urdf.resolve()}:{line}:{column}: error: link 'link1': mesh file "
        "'file:///etc/passwd' is outside the root and the robot's package folders; a robot "
        "config given by the task may only name files inside them"
    ]


def test_a_moveit_package_file_symlinked_out_of_the_root_is_refused(tmp_path: Path) -> None:
    data = ROOT / "tests" / "data" / "moveit"
    ws = tmp_path / "ws"
    shutil.copytree(data, ws)
    urdf = ws / "mini_moveit_config" / "config" / "mini_arm.urdf.xacro"
    outside = tmp_path / "outside.urdf.xacro"
    shutil.move(urdf, outside)
    urdf.symlink_to(outside)
    (ws / "task.yaml").write_text(
        "task: t\nrobot:\n  moveit_config: ./mini_moveit_config\n  package_dirs: [.]\n"
        "stages:\n  - current_state: start\n"
    )
    result = _validate(ws)
    assert result.returncode == 1
    assert result.stdout.splitlines() == [
        f"task.yaml:3:3: error: robot.urdf: urdf file '{urdf}' is outside the root"
    ]
