"""Full start scenes: objects held at the start (with touch links) and allowed-collision pairs.

The task starts with a bottle in the closed hand (the fingers inside it, as
its touch links allow) and a mounting plate overlapping the robot's base (an
allowed pair). Both appear in the solution file's scene, and ``taskc check``
honours them: without them the same motion is rejected.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from taskc.check import check_document
from taskc.cli.app import app
from taskc.record.solution_file import parse_solution

TASK = """\
task: held at the start
robot: panda
start: [ready, close]
scene:
  objects:
    mount: {box: [0.3, 0.3, 0.02], pose: {xyz: [0, 0, 0.01]}}
    bottle: {cylinder: {radius: 0.02, height: 0.12}, pose: {xyz: [0.307, 0, 0.48]}}
  attached:
    bottle: {link: panda_hand, touch_links: [panda_leftfinger, panda_rightfinger]}
  allowed_collisions: [[mount, panda_link0]]
planners:
  cartesian: {cartesian: {}}
stages:
  - current_state: current
  - move_relative: carry
    planner: cartesian
    group: panda_arm
    direction: {frame: world, linear: [0, 0.15, 0.05]}
"""


@pytest.fixture(scope="module")
def planned(tmp_path_factory: pytest.TempPathFactory) -> dict:
    folder = tmp_path_factory.mktemp("held")
    task = folder / "task.yaml"
    task.write_text(TASK, encoding="utf-8")
    result = CliRunner().invoke(app, ["plan", str(task), "--no-record", "--out", str(folder)])
    assert result.exit_code == 0, result.output
    return json.loads((folder / "solution.json").read_text())


def _messages(data: dict) -> list[str]:
    return [f.message for f in check_document(parse_solution(data)).findings]


def test_the_held_object_and_the_allowed_pair_are_in_the_solution_file(planned: dict) -> None:
    scene = planned["scene"]
    assert set(scene["objects"]) == {"mount"}
    held = scene["attached"]["bottle"]
    assert held["link"] == "panda_hand"
    assert held["touch_links"] == ["panda_leftfinger", "panda_rightfinger"]
    assert ["mount", "panda_link0"] in scene["allowed_collisions"]
    assert _messages(planned) == []


def test_the_check_honours_the_touch_links(planned: dict) -> None:
    data = json.loads(json.dumps(planned))
    data["scene"]["attached"]["bottle"]["touch_links"] = []
    assert "start state: panda_leftfinger collides with bottle (held by panda_hand)" in _messages(
        data
    )


def test_the_check_honours_the_allowed_pair(planned: dict) -> None:
    data = json.loads(json.dumps(planned))
    data["scene"]["allowed_collisions"].remove(["mount", "panda_link0"])
    assert "start state: panda_link0 collides with mount" in _messages(data)


def test_the_held_bottle_moves_with_the_hand(planned: dict) -> None:
    # A small post where the bottle's bottom ends up (0.15 m along y, 0.05 m up): the
    # held bottle reaches it, the bottle's start pose is clear of it.
    data = json.loads(json.dumps(planned))
    post = {"sphere": {"radius": 0.01}, "pose": {"xyz": [0.307, 0.15, 0.46]}}
    data["scene"]["objects"]["post"] = post
    assert _messages(data) == ["bottle (held by panda_hand) collides with post"]


@pytest.mark.parametrize(
    ("edit", "expected"),
    [
        (
            ("    bottle: {link: panda_hand,", "    botle: {link: panda_hand,"),
            "scene: attached object 'botle' is not in 'objects' (objects: bottle, mount); "
            "define it there with its pose at the start state",
        ),
        (
            ("touch_links: [panda_leftfinger,", "touch_links: [panda_leftfingr,"),
            "scene.attached.bottle.touch_links[0]: unknown link 'panda_leftfingr' "
            "(did you mean 'panda_leftfinger'?)",
        ),
        (
            ("[[mount, panda_link0]]", "[[mount, panda_lnk0]]"),
            "10:32: error: scene.allowed_collisions[0][1]: unknown object, link, group or "
            "end effector 'panda_lnk0' (did you mean 'panda_link0'?)",
        ),
    ],
)
def test_validate_names_a_bad_start_scene(
    tmp_path: Path, edit: tuple[str, str], expected: str
) -> None:
    task = tmp_path / "task.yaml"
    task.write_text(TASK.replace(*edit), encoding="utf-8")
    result = CliRunner().invoke(app, ["validate", str(task)])
    assert result.exit_code == 1
    assert expected in result.output, result.output
