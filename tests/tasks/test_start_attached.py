"""Objects held at the start given as ``start: {attached: ...}`` (issue 12 item 4's spelling).

A place-only task starts with a bottle in the closed hand, carries it to a stand
and puts it down. Written with ``start.attached`` it plans to the same solution
file as with ``scene.attached`` (timings aside); ``taskc check`` passes on it and
rejects the file once the start scene no longer holds the bottle. Every error
about the held objects points into ``start.attached``.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from typer.testing import CliRunner

from taskc.cli.app import app
from taskc.compiler import compile_task
from taskc.errors import ConfigError
from taskc.spec import load_task

HELD = "    bottle: {link: panda_hand, touch_links: [panda_leftfinger, panda_rightfinger]}\n"

TASK = f"""\
task: place the held bottle
robot: panda
start:
  named: [ready, close]
  attached:
{HELD}scene:
  objects:
    stand: {{box: [0.2, 0.2, 0.3], pose: {{xyz: [0.5, -0.25, 0.15]}}}}
    bottle: {{cylinder: {{radius: 0.02, height: 0.12}}, pose: {{xyz: [0.307, 0, 0.48]}}}}
properties: {{group: panda_arm, eef: hand}}
planners:
  sampling: {{ompl: RRTConnect}}
  cartesian: {{cartesian: {{step_size: 0.01}}}}
max_solutions: 1
stages:
  - current_state: current
  - connect: move to place
    planners: {{panda_arm: sampling}}
    timeout: 5.0
  - serial: place bottle
    stages:
      - move_relative: lower bottle
        planner: cartesian
        ik_frame: panda_hand
        direction: {{frame: world, linear: [0, 0, -1]}}
        distance: [0.03, 0.1]
      - compute_ik: place pose IK
        max_ik_solutions: 2
        stage:
          generate_place_pose: place pose
          object: bottle
          pose: {{frame: world, xyz: [0.5, -0.25, 0.3601]}}
          monitor: current
      - move_to: open hand
        planner: sampling
        group: hand
        goal: open
      - modify_scene: release bottle
        detach: {{object: bottle, link: panda_hand}}
        allow_collisions: {{object: bottle, with: hand}}
      - move_relative: retreat
        planner: cartesian
        ik_frame: panda_hand
        direction: {{frame: panda_hand, linear: [0, 0, -1]}}
        distance: [0.05, 0.1]
"""

SCENE_SPELLING = TASK.replace(
    f"start:\n  named: [ready, close]\n  attached:\n{HELD}", "start: [ready, close]\n"
).replace("properties:", f"  attached:\n{HELD}properties:")
"""The same task with the held bottle under ``scene.attached``."""

TIMINGS = {"planning_time_s", "time_s"}


def _plan(folder: Path, text: str) -> Path:
    folder.mkdir()
    task = folder / "task.yaml"
    task.write_text(text, encoding="utf-8")
    result = CliRunner().invoke(app, ["plan", str(task), "--no-record", "--out", str(folder)])
    assert result.exit_code == 0, result.output
    return folder / "solution.json"


@pytest.fixture(scope="module")
def solutions(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    folder = tmp_path_factory.mktemp("held")
    return _plan(folder / "start", TASK), _plan(folder / "scene", SCENE_SPELLING)


def _without_timings(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _without_timings(v) for k, v in value.items() if k not in TIMINGS}
    if isinstance(value, list):
        return [_without_timings(v) for v in value]
    return value


def _check(path: Path) -> tuple[int, str]:
    result = CliRunner().invoke(app, ["check", str(path)])
    return result.exit_code, result.output


def test_the_scene_spelling_is_the_same_task() -> None:
    assert "start: [ready, close]\n" in SCENE_SPELLING
    assert f"  attached:\n{HELD}properties:" in SCENE_SPELLING


def test_the_start_scene_holds_the_bottle(solutions: tuple[Path, Path]) -> None:
    data = json.loads(solutions[0].read_text())
    assert set(data["scene"]["objects"]) == {"stand"}
    held = data["scene"]["attached"]["bottle"]
    assert held["link"] == "panda_hand"
    assert held["touch_links"] == ["panda_leftfinger", "panda_rightfinger"]
    assert held["pose"]["frame"] == "panda_hand"


def test_both_spellings_give_the_same_solution_file(solutions: tuple[Path, Path]) -> None:
    start, scene = (json.loads(p.read_text()) for p in solutions)
    assert _without_timings(start) == _without_timings(scene)


def test_taskc_check_passes(solutions: tuple[Path, Path]) -> None:
    code, output = _check(solutions[0])
    assert code == 0, output
    assert "1 of 1 solution(s) valid" in output


def test_taskc_check_rejects_a_start_scene_without_the_bottle(
    solutions: tuple[Path, Path], tmp_path: Path
) -> None:
    data = json.loads(solutions[0].read_text())
    del data["scene"]["attached"]["bottle"]
    doctored = tmp_path / "solution.json"
    doctored.write_text(json.dumps(data), encoding="utf-8")
    code, output = _check(doctored)
    assert code == 1
    assert (
        "segment 3 'place bottle/release bottle': detach failed: unknown attached object "
        "'bottle' (none are defined)"
    ) in output


def test_taskc_check_rejects_the_bottle_left_in_the_world(
    solutions: tuple[Path, Path], tmp_path: Path
) -> None:
    data = json.loads(solutions[0].read_text())
    held = data["scene"]["attached"].pop("bottle")
    world = {"frame": "world", "xyz": [0.307, 0, 0.48], "quat": [0, 0, 0, 1]}
    data["scene"]["objects"]["bottle"] = {"cylinder": held["cylinder"], "pose": world}
    doctored = tmp_path / "solution.json"
    doctored.write_text(json.dumps(data), encoding="utf-8")
    code, output = _check(doctored)
    assert code == 1
    assert "start state: panda_leftfinger collides with bottle" in output
    assert "detach failed: object 'bottle' is not attached to the robot" in output


def _validate(tmp_path: Path, text: str) -> str:
    task = tmp_path / "task.yaml"
    task.write_text(text, encoding="utf-8")
    result = CliRunner().invoke(app, ["validate", str(task)])
    assert result.exit_code == 1, result.output
    return result.output


@pytest.mark.parametrize(
    ("edit", "expected"),
    [
        (
            ("    bottle: {link: panda_hand,", "    botle: {link: panda_hand,"),
            "task.yaml:6:5: error: start.attached.botle: attached object 'botle' is not an "
            "object of the scene (objects: bottle, stand); define it under scene.objects with "
            "its pose at the start state",
        ),
        (
            ("{link: panda_hand,", "{link: panda_hnd,"),
            "task.yaml:6:20: error: start.attached.bottle.link: unknown link 'panda_hnd' "
            "(did you mean 'panda_hand'?)",
        ),
        (
            ("touch_links: [panda_leftfinger,", "touch_links: [panda_leftfingr,"),
            "task.yaml:6:46: error: start.attached.bottle.touch_links[0]: unknown link "
            "'panda_leftfingr' (did you mean 'panda_leftfinger'?)",
        ),
        (
            ("touch_links: [panda_leftfinger,", "touch_links: [stand,"),
            "task.yaml:6:46: error: start.attached.bottle.touch_links[0]: unknown link "
            "'stand'; valid: panda_hand,",
        ),
        (
            (HELD, "    bottle: panda_hnd\n"),
            "task.yaml:6:13: error: start.attached.bottle: unknown link 'panda_hnd' "
            "(did you mean 'panda_hand'?)",
        ),
        (
            (f"  named: [ready, close]\n  attached:\n{HELD}", "  {}\n"),
            "task.yaml:4:3: error: start: a start mapping needs 'named', 'joints' or 'attached'",
        ),
    ],
)
def test_validate_points_into_start_attached(
    tmp_path: Path, edit: tuple[str, str], expected: str
) -> None:
    assert edit[0] in TASK
    output = _validate(tmp_path, TASK.replace(*edit))
    assert expected in output, output


def test_held_objects_given_twice_name_both_lines(tmp_path: Path) -> None:
    text = TASK.replace("properties:", "  attached: {stand: panda_link0}\nproperties:")
    output = _validate(tmp_path, text)
    assert (
        "task.yaml:5:3: error: start.attached: the objects held at the start are given twice, "
        "under start.attached (line 5) and scene.attached (line 11); give them in one place, "
        "preferably start.attached"
    ) in output, output


def test_held_objects_given_twice_name_an_included_scene_file(tmp_path: Path) -> None:
    (tmp_path / "scene.yaml").write_text(
        "objects:\n  bottle: {sphere: {radius: 0.02}, pose: {xyz: [0.3, 0, 0.5]}}\n"
        "attached: {bottle: panda_hand}\n",
        encoding="utf-8",
    )
    text = (
        "task: twice\nrobot: panda\nstart: {attached: {bottle: panda_hand}}\n"
        "scene: {include: scene.yaml}\nstages:\n  - current_state: current\n"
    )
    output = _validate(tmp_path, text)
    scene_file = tmp_path / "scene.yaml"
    assert (
        "task.yaml:3:9: error: start.attached: the objects held at the start are given twice, "
        f"under start.attached (line 3) and scene.attached ({scene_file}:3); give them in one "
        "place, preferably start.attached"
    ) in output, output


def test_the_start_scene_is_built_from_start_attached(tmp_path: Path) -> None:
    # Without validate, the build itself reports the attachment at start.attached.
    task = tmp_path / "task.yaml"
    task.write_text(TASK.replace("{link: panda_hand,", "{link: panda_hnd,"), encoding="utf-8")
    with pytest.raises(ConfigError) as raised:
        compile_task(load_task(task))
    (diagnostic,) = raised.value.diagnostics
    assert (diagnostic.line, diagnostic.column, diagnostic.path) == (6, 13, "start.attached.bottle")
    assert diagnostic.message == (
        "attach link: unknown link 'panda_hnd' (did you mean 'panda_hand'?)"
    )


def test_a_held_object_in_collision_fails_the_current_state(tmp_path: Path) -> None:
    # As in MTC, a start state in collision is a planning failure, not a file error.
    task = tmp_path / "task.yaml"
    text = TASK.replace(HELD, "    bottle: panda_hand\n")
    task.write_text(text, encoding="utf-8")
    result = CliRunner().invoke(app, ["plan", str(task), "--no-record", "--out", str(tmp_path)])
    assert result.exit_code != 0
    assert (
        "place the held bottle/current (0/1): start state in collision: "
        "bottle – panda_leftfinger, bottle – panda_rightfinger"
    ) in result.output, result.output
