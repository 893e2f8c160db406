"""The scene is built from the typed spec; its errors point at the offending node."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from taskc.compiler.build import compile_task
from taskc.errors import ConfigError
from taskc.spec import load_task

HEAD = """\
task: scene errors
robot: panda
scene:
  objects:
    table: {box: [0.4, 0.5, 0.1], pose: {xyz: [0.5, -0.25, -0.05]}}
"""
TAIL = """\
start: ready
planners:
  interpolation: {joint_interpolation: {}}
stages:
  - current_state: start
  - move_to: home
    group: panda_arm
    planner: interpolation
    goal: ready
"""
CYCLE = """\
    cup:
      cylinder: {radius: 0.02, height: 0.1}
      pose: {frame: saucer/rim, xyz: [0, 0, 0.1]}
    saucer:
      cylinder: {radius: 0.05, height: 0.01}
      pose: {frame: cup}
      subframes: {rim: {xyz: [0, 0, 0.005]}}
    lid: {sphere: {radius: 0.01}, pose: {frame: lid}}
"""


def _write(tmp_path: Path, objects: str) -> Path:
    path = tmp_path / "task.yaml"
    path.write_text(HEAD + objects + TAIL, encoding="utf-8")
    return path


def _validate(path: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "taskc", "validate", str(path)],
        capture_output=True,
        text=True,
        check=False,
    )


def test_frame_cycles_are_reported_at_their_line_by_validate_and_the_compiler(
    tmp_path: Path,
) -> None:
    path = _write(tmp_path, CYCLE)
    expected = [
        f"{path}:8:21: error: scene.objects.cup.pose.frame: frame 'saucer/rim' of 'cup' leads "
        "back to it (cup → saucer → cup); place one of them in the world or on a link",
        f"{path}:11:21: error: scene.objects.saucer.pose.frame: frame 'cup' of 'saucer' leads "
        "back to it (saucer → cup → saucer); place one of them in the world or on a link",
        f"{path}:13:49: error: scene.objects.lid.pose.frame: object 'lid' cannot be placed in "
        "its own frame; use world, a link or another object",
    ]
    result = _validate(path)
    assert result.returncode == 1
    assert [line for line in result.stdout.splitlines() if ": error: " in line] == expected
    with pytest.raises(ConfigError) as info:
        compile_task(load_task(path))
    assert [str(d) for d in info.value.diagnostics] == expected


def test_a_missing_mesh_found_by_the_compiler_has_its_line(tmp_path: Path) -> None:
    path = _write(tmp_path, "    part: {mesh: {file: nosuch.stl}, pose: {xyz: [0.5, 0, 0.1]}}\n")
    with pytest.raises(ConfigError) as info:
        compile_task(load_task(path))
    assert [str(d) for d in info.value.diagnostics] == [
        f"{path}:6:25: error: scene.objects.part.mesh.file: mesh file 'nosuch.stl' not found "
        f"(looked for '{tmp_path / 'nosuch.stl'}')"
    ]
    plan = subprocess.run(
        [sys.executable, "-m", "taskc", "plan", str(path), "-o", str(tmp_path / "out")],
        capture_output=True,
        text=True,
        check=False,
    )
    assert plan.returncode != 0
    assert f"{path}:6:25: error: scene.objects.part.mesh.file: mesh file" in plan.stderr


def test_the_task_path_never_loads_the_solution_file_scene_reader() -> None:
    """The scene is validated once, by the schema: compiling builds it from the spec models."""
    code = (
        "import sys, glob\n"
        "from taskc.compiler.build import compile_task\n"
        "from taskc.spec import load_task\n"
        "for path in sorted(glob.glob('tasks/*.yaml')):\n"
        "    compile_task(load_task(path))\n"
        "print('taskc.scene.serialize' in sys.modules)\n"
    )
    root = Path(__file__).parents[2]
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=root
    )
    assert result.stdout.strip() == "False"


def test_the_start_scene_is_the_one_the_yaml_describes() -> None:
    """Built from the spec, the scene equals what the plain-data reader makes of the YAML."""
    import numpy as np

    from taskc.scene.serialize import scene_from_dict

    root = Path(__file__).parents[2]
    for path in sorted((root / "tasks").glob("*.yaml")):
        loaded = load_task(path)
        compiled = compile_task(loaded)
        scene = compiled.start_scene
        plain = loaded.spec.scene.model_dump(by_alias=True, exclude_none=True)
        again = scene_from_dict(compiled.robot, plain, scene.q, base_dir=loaded.directory)
        assert sorted(scene.objects) == sorted(again.objects), path.name
        for name, obj in scene.objects.items():
            other = again.objects[name]
            assert obj.shape == other.shape, name
            assert np.allclose(obj.pose.homogeneous, other.pose.homogeneous, atol=1e-9), name
