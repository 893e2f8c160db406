"""``validate`` checks scene meshes: the file exists, is a regular file and is a mesh."""

from __future__ import annotations

import os
import struct
from pathlib import Path

from taskc.compiler.validation import validate_task_file

TASK = """\
task: meshes
robot: panda
start: ready
scene:
  objects:
    part: {{mesh: {{file: {file}}}, pose: {{xyz: [0.5, 0.0, 0.1]}}}}
stages:
  - current_state: start
  - modify_scene: add a part
    add:
      extra: {{mesh: {{file: {extra}}}, pose: {{xyz: [0.5, 0.3, 0.1]}}}}
"""


def binary_stl(path: Path) -> Path:
    """One triangle, in binary STL."""
    triangle = struct.pack("<12fH", 0, 0, 1, 0, 0, 0, 0.1, 0, 0, 0, 0.1, 0, 0)
    path.write_bytes(b"\0" * 80 + struct.pack("<I", 1) + triangle)
    return path


def validate(tmp_path: Path, file: str, extra: str = "part.stl") -> list[str]:
    task = tmp_path / "task.yaml"
    task.write_text(TASK.format(file=file, extra=extra), encoding="utf-8")
    return [str(d) for d in validate_task_file(task)]


def test_meshes_that_exist_and_load_pass(tmp_path):
    binary_stl(tmp_path / "part.stl")
    (tmp_path / "ascii.stl").write_text("solid x\n facet normal 0 0 1\n endfacet\nendsolid x\n")
    assert validate(tmp_path, "part.stl") == []
    assert validate(tmp_path, "ascii.stl") == []


def test_a_missing_mesh_is_a_located_error(tmp_path):
    binary_stl(tmp_path / "part.stl")
    assert validate(tmp_path, "meshes/gone.stl") == [
        f"{tmp_path / 'task.yaml'}:6:25: error: scene.objects.part.mesh.file: "
        f"mesh file not found: '{tmp_path / 'meshes/gone.stl'}'"
    ]


def test_a_file_that_is_not_a_mesh_is_a_located_error(tmp_path):
    binary_stl(tmp_path / "part.stl")
    (tmp_path / "junk.stl").write_text("not a mesh")
    assert validate(tmp_path, "part.stl", extra="junk.stl") == [
        f"{tmp_path / 'task.yaml'}:11:28: error: stages[1].add.extra.mesh.file: "
        f"mesh file '{tmp_path / 'junk.stl'}' is not an STL file (neither binary STL with a "
        "matching triangle count nor ASCII STL)"
    ]


def test_a_fifo_or_a_device_is_refused_without_reading(tmp_path):
    binary_stl(tmp_path / "part.stl")
    os.mkfifo(tmp_path / "pipe.stl")
    assert validate(tmp_path, "pipe.stl") == [
        f"{tmp_path / 'task.yaml'}:6:25: error: scene.objects.part.mesh.file: "
        f"mesh file '{tmp_path / 'pipe.stl'}' is not a regular file"
    ]
    assert validate(tmp_path, "/dev/zero")[0].endswith(
        "mesh file '/dev/zero' is not a regular file"
    )
