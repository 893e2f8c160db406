"""Robot configs are read by the task files' loader: YAML 1.2 core schema, duplicates, limits."""

from __future__ import annotations

from pathlib import Path

import pytest

from taskc.errors import RobotConfigError
from taskc.robot import clear_cache, load_robot
from taskc.robot.resources import bundled_dir
from taskc.spec import load_yaml

TESTBOT_URDF = bundled_dir() / "testbot" / "testbot.urdf"

CONFIG = """\
name: on
description: no
urdf: testbot.urdf
default_acceleration_limit: 1e-3
groups:
  arm: {chain: {base: base_link, tip: flange}}
  gripper: {joints: [finger_joint]}
velocity_limits: {joint1: 1e-1}
"""


def write(tmp_path: Path, text: str) -> Path:
    (tmp_path / "testbot.urdf").write_text(TESTBOT_URDF.read_text())
    path = tmp_path / "robot.yaml"
    path.write_text(text)
    clear_cache()
    return path


def errors(path: Path) -> list[str]:
    with pytest.raises(RobotConfigError) as info:
        load_robot(path)
    return str(info.value).splitlines()


def test_on_no_and_exponents_mean_what_they_mean_in_a_task_file(tmp_path: Path) -> None:
    robot = load_robot(write(tmp_path, CONFIG))
    task = load_yaml("task.yaml", "task: on\nrobot: no\ntimeout: 1e-3\n").data
    assert (robot.name, robot.description) == (task["task"], task["robot"]) == ("on", "no")
    assert robot.acceleration_limits[0] == task["timeout"] == 0.001
    assert robot.velocity_limits[0] == pytest.approx(0.1)


def test_yes_is_not_a_number_in_either(tmp_path: Path) -> None:
    path = write(tmp_path, CONFIG.replace("joint1: 1e-1", "joint1: yes"))
    assert errors(path) == [
        f"{path}:8:19: error: velocity_limits.joint1: expected a number, got 'yes'"
    ]


def test_duplicate_keys_are_errors_as_in_a_task_file(tmp_path: Path) -> None:
    text = CONFIG + "groups:\n  arm: {joints: [joint1]}\nname: twice\n"
    path = write(tmp_path, text)
    task = load_yaml("task.yaml", text)
    assert [d.message for d in task.diagnostics] == [
        "duplicate key 'groups' (first defined at line 5)",
        "duplicate key 'name' (first defined at line 1)",
    ]
    assert errors(path) == [
        f"{path}:9:1: error: groups: duplicate key 'groups' (first defined at line 5)",
        f"{path}:11:1: error: name: duplicate key 'name' (first defined at line 1)",
    ]


def test_includes_are_plain_keys_in_a_robot_config(tmp_path: Path) -> None:
    (tmp_path / "groups.yaml").write_text("arm: {joints: [joint1]}\n")
    path = write(tmp_path, CONFIG.replace("groups:\n", "groups: {include: groups.yaml}\nx:\n"))
    assert errors(path)[0] == (
        f"{path}:5:10: error: groups.include: expected a mapping, got 'groups.yaml'"
    )
