"""Robot-name checks, monitor references and the robot-names cache."""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import pytest

from taskc.compiler import robot_names as names_module
from taskc.compiler.monitors import MonitorError, resolve_monitor
from taskc.compiler.robot_names import robot_names
from taskc.compiler.tree import expand
from taskc.compiler.validation import validate_task_file
from taskc.spec import load_task

TASK = """\
task: t
robot: panda
planners:
  p: {joint_interpolation: {}}
stages:
  - current_state: start
  - move_to: open hand
    planner: p
    group: hand
    goal: {goal}
"""


def _task(goal: str) -> str:
    return TASK.replace("{goal}", goal)


def _messages(tmp_path: Path, text: str) -> list[str]:
    path = tmp_path / "task.yaml"
    path.write_text(text, encoding="utf-8")
    return [d.message for d in validate_task_file(path)]


def test_goal_in_limits_is_valid(tmp_path: Path) -> None:
    assert _messages(tmp_path, _task("{joints: {panda_finger_joint1: 0.02}}")) == []


def test_goal_outside_limits_is_a_warning(tmp_path: Path) -> None:
    # As in MTC: the stage fails when planned; the rest of the task still plans.
    path = tmp_path / "task.yaml"
    path.write_text(_task("{joints: {panda_finger_joint1: 0.5}}"), encoding="utf-8")
    [diagnostic] = validate_task_file(path)
    assert diagnostic.severity == "warning"
    assert diagnostic.message == (
        "panda_finger_joint1 = 0.5 is outside its limits [0, 0.04]; this goal fails when planned"
    )


def test_start_outside_limits_is_an_error(tmp_path: Path) -> None:
    path = tmp_path / "task.yaml"
    text = _task("open").replace(
        "planners:", "start: {joints: {panda_finger_joint1: 0.5}}\nplanners:"
    )
    path.write_text(text, encoding="utf-8")
    assert [(d.severity, d.message) for d in validate_task_file(path)] == [
        ("error", "panda_finger_joint1 = 0.5 is outside its limits [0, 0.04]")
    ]


def test_named_state_of_another_group(tmp_path: Path) -> None:
    [message] = _messages(tmp_path, _task("extended"))
    assert message == "named state 'extended' belongs to group 'panda_arm', not 'hand'"


def test_inherited_group_is_used(tmp_path: Path) -> None:
    text = _task("open").replace("    group: hand\n", "")
    text = text.replace("stages:\n", "properties: {group: panda_arm}\nstages:\n", 1)
    [message] = _messages(tmp_path, text)
    assert message == "named state 'open' belongs to group 'hand', not 'panda_arm'"


def test_monitor_resolution_by_path_and_by_name() -> None:
    root = expand(load_task(Path(__file__).parents[2] / "tasks" / "pick_place.yaml").spec)
    generator = next(n for n in root.walk() if n.type == "generate_grasp_pose")
    assert resolve_monitor(root, generator, "open hand").path == "open hand"
    assert (
        resolve_monitor(root, generator, "place object/open hand").path == "place object/open hand"
    )
    assert resolve_monitor(root, generator, "detach object").path == "place object/detach object"
    with pytest.raises(MonitorError, match="did you mean 'open hand'"):
        resolve_monitor(root, generator, "open hnd")
    with pytest.raises(MonitorError, match="it contains this stage"):
        resolve_monitor(root, generator, "pick object")


def test_robot_names_are_cached_on_disk(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("TASKC_CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(names_module, "_MEMO", {})
    first = robot_names("panda")
    [cache] = tmp_path.glob("robot-panda-*.json")
    data = json.loads(cache.read_text(encoding="utf-8"))
    assert data["format"] == names_module.FORMAT
    assert {Path(s[0]).suffix for s in data["sources"]} >= {".yaml", ".urdf", ".srdf"}
    monkeypatch.setattr(names_module, "_MEMO", {})
    assert robot_names("panda") == first
    assert first.end_effectors["hand"]["parent_link"] == "panda_link8"
    # a changed source file invalidates the cache
    data["sources"][0][1] -= 1
    cache.write_text(json.dumps(data), encoding="utf-8")
    assert names_module._read(cache) is None


def test_validate_with_a_warm_cache_does_not_import_pinocchio(tmp_path: Path) -> None:
    import subprocess

    env = {**os.environ, "TASKC_CACHE_DIR": str(tmp_path)}
    task = str(Path(__file__).parents[2] / "tasks" / "pick_place.yaml")
    code = (
        "import sys\n"
        "from taskc.compiler.validation import validate_task_file\n"
        f"assert validate_task_file({task!r}) == []\n"
        "print('pinocchio' in sys.modules)\n"
    )
    run = [sys.executable, "-c", code]
    subprocess.run(run, env=env, check=True, capture_output=True)  # fills the cache
    out = subprocess.run(run, env=env, check=True, capture_output=True, text=True)
    assert out.stdout.strip() == "False"


SUBFRAME_TASK = """\
task: t
robot: panda
scene:
  objects:
    bottle:
      cylinder: {radius: 0.03, height: 0.2}
      pose: {xyz: [0.5, 0, 0.1]}
      subframes: {tip: {xyz: [0, 0, 0.1]}}
planners:
  c: {cartesian: {}}
stages:
  - current_state: start
  - move_relative: up
    planner: c
    group: panda_arm
    ik_frame: {frame}
    direction: {linear: [0, 0, 1]}
    distance: 0.05
"""


def test_object_subframe_is_an_ik_frame(tmp_path: Path) -> None:
    assert _messages(tmp_path, SUBFRAME_TASK.replace("{frame}", "bottle/tip")) == []


def test_unknown_object_subframe_suggests_the_known_one(tmp_path: Path) -> None:
    [message] = _messages(tmp_path, SUBFRAME_TASK.replace("{frame}", "bottle/tipp"))
    assert message == "unknown link or object 'bottle/tipp' (did you mean 'bottle/tip'?)"
