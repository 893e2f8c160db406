"""Fuzzing: mutated task files, robot configs and includes only ever yield diagnostics."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from taskc.errors import ConfigError, Diagnostic, RobotConfigError
from taskc.robot import clear_cache, load_robot
from taskc.robot.resources import bundled_dir
from taskc.spec import load_task, registry, validate_file

PICK_PLACE = (Path(__file__).parents[2] / "tasks" / "pick_place.yaml").read_text(encoding="utf-8")
LINES = PICK_PLACE.splitlines(keepends=True)
TESTBOT_URDF = bundled_dir() / "testbot" / "testbot.urdf"

FUZZ = settings(
    max_examples=120,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
    derandomize=True,
)

KEYS = [
    *registry.type_names(),
    "task", "robot", "scene", "start", "properties", "planners", "templates", "stages",
    "stage", "objects", "box", "pose", "xyz", "rpy", "quat", "frame", "link", "joints",
    "direction", "distance", "linear", "angular", "planner", "goal", "group", "cost",
    "include", "monitor", "ompl", "cartesian", "attach", "object", "with", "path_length",
]  # fmt: skip

YAML_CHARS = st.sampled_from([*"{}[]:,-&*!|>'\"#%@`?<= \n\n\t.0123456789abcxyz_", "  ", "- "])


def check(text: str) -> None:
    diagnostics = validate_file("fuzz.yaml", text)
    assert all(isinstance(d, Diagnostic) for d in diagnostics)
    for d in diagnostics:
        assert str(d)
        assert d.line >= 0 and d.column >= 0
    try:
        load_task("fuzz.yaml", text)
    except ConfigError as error:
        assert error.diagnostics


@FUZZ
@given(st.lists(YAML_CHARS, max_size=80).map("".join))
def test_random_yaml_text(text: str) -> None:
    check(text)


@st.composite
def mutated(draw: st.DrawFn) -> str:
    lines = list(LINES)
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(lines) - 1))
        kind = draw(st.sampled_from(["drop", "dup", "swap", "char", "indent", "value"]))
        if kind == "drop":
            del lines[i]
        elif kind == "dup":
            lines.insert(i, lines[i])
        elif kind == "swap":
            j = draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
        elif kind == "char":
            line = lines[i]
            k = draw(st.integers(0, len(line)))
            lines[i] = line[:k] + draw(YAML_CHARS) + line[k + 1 :]
        elif kind == "indent":
            lines[i] = draw(st.sampled_from(["", " ", "    ", "\t"])) + lines[i].lstrip(" ")
        else:
            key, sep, _ = lines[i].partition(":")
            scalar = draw(
                st.sampled_from(["-1", "0", "1e309", "abc", "[]", "{}", "~", "[1, 2]", "yes"])
            )
            lines[i] = f"{key}{sep} {scalar}\n" if sep else lines[i]
        if not lines:
            break
    return "".join(lines)


@FUZZ
@given(mutated())
def test_mutated_pick_place(text: str) -> None:
    check(text)


scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-3, 3),
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from(KEYS),
    st.text(max_size=5),
)
trees = st.recursive(
    scalars,
    lambda children: st.one_of(
        st.lists(children, max_size=4), st.dictionaries(st.sampled_from(KEYS), children, max_size=4)
    ),
    max_leaves=25,
)


@FUZZ
@given(st.dictionaries(st.sampled_from(KEYS), trees, max_size=6))
def test_random_documents(data: dict[str, Any]) -> None:
    check(yaml.safe_dump(data, sort_keys=False))


@FUZZ
@given(st.lists(st.dictionaries(st.sampled_from(KEYS), trees, min_size=1, max_size=4), max_size=4))
def test_random_stage_lists(stages: list[dict[str, Any]]) -> None:
    check(yaml.safe_dump({"task": "t", "robot": "panda", "stages": stages}, sort_keys=False))


# -- robot configs: read by the same loader, validated by their own schema ----------------------

ROBOT_CONFIG = """\
name: fuzzbot
description: a test robot
urdf: testbot.urdf
default_acceleration_limit: 1.0
groups:
  arm: {chain: {base: base_link, tip: flange}}
  gripper: {joints: [finger_joint]}
end_effectors:
  hand: {group: gripper, parent_link: flange, parent_group: arm}
named_states:
  gripper:
    open: {finger_joint: 0.02}
tool_frames:
  tcp: {parent: flange, xyz: [0, 0, 0.1]}
velocity_limits: {joint1: 1.0}
disabled_collisions: [[link1, link2]]
"""
ROBOT_LINES = ROBOT_CONFIG.splitlines(keepends=True)
ROBOT_SCALARS = ["-1", "0", "1e309", "on", "no", "[]", "{}", "~", "&a [*a]", "*x", "{include: x}"]


@st.composite
def mutated_robot_config(draw: st.DrawFn) -> str:
    lines = list(ROBOT_LINES)
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(lines) - 1))
        kind = draw(st.sampled_from(["drop", "dup", "char", "indent", "value"]))
        if kind == "drop":
            del lines[i]
        elif kind == "dup":
            lines.insert(i, lines[i])
        elif kind == "char":
            k = draw(st.integers(0, len(lines[i])))
            lines[i] = lines[i][:k] + draw(YAML_CHARS) + lines[i][k + 1 :]
        elif kind == "indent":
            lines[i] = draw(st.sampled_from(["", " ", "    ", "\t"])) + lines[i].lstrip(" ")
        else:
            key, sep, _ = lines[i].partition(":")
            lines[i] = f"{key}{sep} {draw(st.sampled_from(ROBOT_SCALARS))}\n" if sep else lines[i]
        if not lines:
            break
    return "".join(lines)


@settings(FUZZ, max_examples=60)
@given(mutated_robot_config())
def test_mutated_robot_configs(text: str) -> None:
    with tempfile.TemporaryDirectory() as folder:
        (Path(folder) / "testbot.urdf").write_text(TESTBOT_URDF.read_text())
        config = Path(folder) / "robot.yaml"
        config.write_text(text)
        clear_cache()
        try:
            load_robot(config)
        except RobotConfigError as error:
            assert error.diagnostics
            for d in error.diagnostics:
                assert str(d) and d.line >= 0 and d.column >= 0


# -- includes: every target is read only if it is a regular file inside the root ----------------

TARGETS = [
    "part.yaml", "sub/part.yaml", "../outside.yaml", "/etc/passwd", "/dev/zero", "pipe.yaml",
    "sub", "link.yaml", "missing.yaml", "task.yaml", "sub/../part.yaml", "~/x.yaml", "",
]  # fmt: skip
PLACES = ["scene: {include: %s}", "templates: {t: {include: %s}}", "max_solutions: {include: %s}"]


@settings(FUZZ, max_examples=60)
@given(st.lists(st.tuples(st.sampled_from(PLACES), st.sampled_from(TARGETS)), max_size=3))
def test_random_includes(includes: list[tuple[str, str]]) -> None:
    with tempfile.TemporaryDirectory() as base:
        root = Path(base) / "root"
        (root / "sub").mkdir(parents=True)
        (Path(base) / "outside.yaml").write_text("secret: 1\n")
        (root / "part.yaml").write_text("{include: sub/part.yaml}\n")
        (root / "sub" / "part.yaml").write_text("objects: {}\n")
        (root / "link.yaml").symlink_to(Path(base) / "outside.yaml")
        os.mkfifo(root / "pipe.yaml")
        lines = ["task: t", "robot: panda", "stages: [{current_state: s}]"]
        lines += [place % (target or "''") for place, target in includes]
        task = root / "task.yaml"
        task.write_text("\n".join(lines) + "\n")
        for d in validate_file(task):
            assert str(d) and d.line >= 0 and d.column >= 0
            assert "secret" not in d.message
