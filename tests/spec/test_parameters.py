"""Task parameters: defaults, $name references, $$ escapes, overrides, located errors."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from taskc.cli.app import app
from taskc.errors import ConfigError
from taskc.spec import load_task, validate_file
from taskc.spec.parameters import parse_assignment

TASK = """\
parameters:
  object_x: 0.5
  label: abc
  pose: {xyz: [0.5, -0.25, 0.125]}
task: $$object_x task
robot: testbot
scene:
  objects:
    a: {box: [0.1, 0.1, 0.1], pose: {xyz: [$object_x, 0.0, 0.5]}}
    b: {box: [0.1, 0.1, 0.1], pose: $pose}
stages:
  - current_state: $label
"""


def write(tmp_path: Path, text: str = TASK) -> Path:
    path = tmp_path / "task.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def column(path: Path, line: int, text: str) -> int:
    """The 1-based column of ``text`` on ``line`` of ``path``."""
    return path.read_text(encoding="utf-8").splitlines()[line - 1].index(text) + 1


def messages(path: Path, **params: object) -> list[str]:
    return [str(d) for d in validate_file(path, params=params)]


def test_defaults_replace_references_and_keep_their_types(tmp_path: Path) -> None:
    loaded = load_task(write(tmp_path))
    objects = loaded.spec.scene.objects
    assert objects["a"].pose.xyz == (0.5, 0.0, 0.5)
    assert objects["b"].pose.xyz == (0.5, -0.25, 0.125)
    assert loaded.spec.stages[0].name == "abc"
    assert loaded.spec.task == "$object_x task"  # $$ is a literal $
    assert loaded.parameters == {
        "object_x": 0.5,
        "label": "abc",
        "pose": {"xyz": [0.5, -0.25, 0.125]},
    }


def test_overrides_replace_defaults(tmp_path: Path) -> None:
    loaded = load_task(
        write(tmp_path), params={"object_x": 1, "pose": {"xyz": [0, 0, 1]}, "label": "x"}
    )
    assert loaded.spec.scene.objects["a"].pose.xyz == (1.0, 0.0, 0.5)
    assert loaded.spec.scene.objects["b"].pose.xyz == (0.0, 0.0, 1.0)
    assert loaded.spec.stages[0].name == "x"


def test_an_unknown_reference_is_located_with_the_closest_name(tmp_path: Path) -> None:
    path = write(tmp_path, TASK.replace("[$object_x,", "[$objet_x,"))
    col = column(path, 9, "$objet_x")
    assert messages(path) == [
        f"{path}:2:3: warning: parameters.object_x: parameter 'object_x' is not used: no value "
        "of the task is '$object_x'",
        f"{path}:9:{col}: error: scene.objects.a.pose.xyz[0]: '$objet_x': unknown parameter "
        "'objet_x' (did you mean 'object_x'?); declare it under 'parameters:' (or write "
        "'$$objet_x' for the text '$objet_x')",
    ]


def test_a_bad_value_points_at_the_reference_and_names_the_parameter(tmp_path: Path) -> None:
    path = write(tmp_path, TASK.replace("object_x: 0.5", "object_x: abc"))
    col = column(path, 9, "$object_x")
    assert messages(path) == [
        f"{path}:9:{col}: error: scene.objects.a.pose.xyz[0]: expected a number, got 'abc' "
        f"(from parameter 'object_x' at {path}:2:13)"
    ]


def test_an_error_inside_a_substituted_mapping_names_the_parameter(tmp_path: Path) -> None:
    path = write(tmp_path)
    found = messages(path, pose={"xyz": [0, 0]})
    assert len(found) == 1
    col = column(path, 10, "$pose")
    assert found[0].startswith(f"{path}:10:{col}: error: scene.objects.b.pose.xyz: ")
    assert found[0].endswith("(from parameter 'pose' given as an override)")


def test_an_override_of_another_type_is_an_error_at_the_parameter(tmp_path: Path) -> None:
    path = write(tmp_path)
    assert messages(path, object_x="abc", label=3) == [
        f"{path}:2:13: error: parameters.object_x: parameter 'object_x' given as an override: "
        "expected a number (the type of the default 0.5), got 'abc'",
        f"{path}:3:10: error: parameters.label: parameter 'label' given as an override: "
        "expected a string (the type of the default 'abc'), got 3",
    ]


def test_an_unknown_override_is_an_error(tmp_path: Path) -> None:
    path = write(tmp_path)
    with pytest.raises(ConfigError) as info:
        load_task(path, params={"objectx": 1.0})
    assert [str(d) for d in info.value.diagnostics] == [
        f"{path}:1:1: error: parameters: cannot set parameter 'objectx' (given as an override): "
        "unknown parameter 'objectx' (did you mean 'object_x'?)"
    ]


def test_a_default_is_required_and_names_are_identifiers(tmp_path: Path) -> None:
    path = write(tmp_path, TASK.replace("  label: abc\n", "  label:\n  2d: 1\n"))
    found = messages(path)
    assert (
        f"{path}:3:9: error: parameters.label: parameter 'label' needs a default value: a "
        "number, string, boolean, list or mapping (its type is the parameter's type)" in found
    )
    assert (
        f"{path}:4:3: error: parameters.2d: '2d' is not a parameter name: use letters, "
        "digits and '_', not starting with a digit" in found
    )


def test_parse_assignment_reads_yaml() -> None:
    assert parse_assignment("x=0.45") == ("x", 0.45)
    assert parse_assignment("pose={xyz: [1, 2, 3]}") == ("pose", {"xyz": [1, 2, 3]})
    assert parse_assignment("name=no") == ("name", "no")  # YAML 1.2: a string
    with pytest.raises(ValueError, match="is not NAME=VALUE"):
        parse_assignment("0.45")


def test_cli_validate_and_plan_take_params(tmp_path: Path) -> None:
    path = write(tmp_path)
    runner = CliRunner()
    ok = runner.invoke(app, ["validate", str(path), "--param", "object_x=0.2"])
    assert ok.exit_code == 0, ok.output
    bad = runner.invoke(app, ["validate", str(path), "-p", "object_x=[1"])
    assert bad.exit_code == 1
    assert "error: --param object_x: the value '[1' is not valid YAML" in bad.output
    wrong = runner.invoke(app, ["plan", str(path), "-p", "object_x=abc", "-o", str(tmp_path)])
    assert wrong.exit_code == 1
    assert (
        f"{path}:2:13: error: parameters.object_x: parameter 'object_x' given by --param "
        "object_x: expected a number (the type of the default 0.5), got 'abc'"
    ) in wrong.output
