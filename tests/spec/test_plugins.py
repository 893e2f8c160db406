"""Stage types registered by plugins (``plugins:``) validate like built-in ones, when trusted.

Without trust nothing is imported: the plugin's stages are kept unchecked, with a
warning, and the interface check assumes nothing about their role.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator
from pathlib import Path
from typing import ClassVar

import pytest
from pydantic import Field

from taskc.spec import registry, validate_file
from taskc.spec.fields import Name, Positive
from taskc.spec.stages.base import NAME_DESCRIPTION, DirectedSpec

PLUGIN = '''
from typing import ClassVar
from pydantic import Field
from taskc.spec import registry
from taskc.spec.fields import Name, Positive
from taskc.spec.stages.base import NAME_DESCRIPTION, DirectedSpec


class PourSpec(DirectedSpec):
    """Tilts the bottle."""

    TYPE: ClassVar[str] = "pour"
    name: Name = Field(alias="pour", description=NAME_DESCRIPTION)
    angle: Positive = Field(description="Tilt in rad.")


registry.register(registry.StageType("pour", PourSpec, "propagator", "my_pour:Pour", builtin=False))
'''

TASK = """\
task: t
robot: panda
plugins: [my_pour]
stages:
  - current_state: start
  - serial: s
    stages:
      - pour: pour
        angle: {angle}
"""


@pytest.fixture
def plugin(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    (tmp_path / "my_pour.py").write_text(PLUGIN)
    monkeypatch.syspath_prepend(str(tmp_path))
    yield tmp_path
    registry.unregister("pour")
    sys.modules.pop("my_pour", None)


def test_plugin_stage_types_are_validated(plugin: Path) -> None:
    assert validate_file(plugin / "ok.yaml", TASK.format(angle="1.2"), trust_plugins=True) == []
    [d] = validate_file(plugin / "bad.yaml", TASK.format(angle="-1"), trust_plugins=True)
    assert (d.line, d.column, d.path) == (9, 16, "stages[1].stages[0].angle")
    assert d.message == "must be greater than 0, got -1"


def test_plugin_stage_errors_are_located_and_explained(plugin: Path) -> None:
    text = TASK.format(angle="1.2").replace("angle: 1.2", "angl: 1.2")
    assert [
        (d.line, d.column, d.path, d.message)
        for d in validate_file(plugin / "t.yaml", text, trust_plugins=True)
    ] == [
        (8, 9, "stages[1].stages[0]", "missing required key 'angle'"),
        (9, 9, "stages[1].stages[0].angl", "unknown key 'angl' (did you mean 'angle'?)"),
    ]


def test_unregistering_restores_the_builtin_schema(plugin: Path) -> None:
    validate_file(plugin / "ok.yaml", TASK.format(angle="1.2"), trust_plugins=True)
    registry.unregister("pour")
    [d] = validate_file(plugin / "x.yaml", TASK.replace("plugins: [my_pour]\n", ""))
    assert d.message.startswith("unknown stage type 'pour'")


def test_a_failing_plugin_is_a_diagnostic(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "broken_plugin.py").write_text("raise RuntimeError('boom')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    text = "task: t\nrobot: panda\nplugins: [broken_plugin]\nstages: [{noop: n}]\n"
    [d] = validate_file(tmp_path / "t.yaml", text, trust_plugins=True)
    assert (d.line, d.column, d.path) == (3, 11, "plugins[0]")
    assert d.message == "cannot import plugin 'broken_plugin': RuntimeError: boom"


def test_registering_checks_the_entry() -> None:
    class Bad(DirectedSpec):
        TYPE: ClassVar[str] = "bad"
        name: Name = Field(alias="wrong", description=NAME_DESCRIPTION)
        angle: Positive = Field(description="rad")

    with pytest.raises(ValueError, match="must be aliased 'bad'"):
        registry.register(registry.StageType("bad", Bad, "propagator", "x:Bad", builtin=False))
    with pytest.raises(ValueError, match="already registered"):
        registry.register(registry.get("noop"))


# -- untrusted: nothing imported, plugin stages kept unchecked ---------------------------------

NOT_CHECKED = (
    "stage 'pour' of type 'pour' was not checked: its type is not built in and may come "
    "from plugin 'my_pour', which taskc does not import without --trust-plugins; pass "
    "--trust-plugins (or set TASKC_TRUST_PLUGINS=1) to import and check it"
)


def _seen(diagnostics: list) -> list[tuple[str, int, int, str, str]]:
    return [(d.severity, d.line, d.column, d.path, d.message) for d in diagnostics]


def test_without_trust_the_plugin_is_not_imported_and_its_stage_is_a_warning(
    plugin: Path,
) -> None:
    from taskc.compiler.validation import validate_task_file

    found = validate_task_file(
        plugin / "t.yaml", TASK.format(angle="-1"), trust_plugins=False
    )  # -1 is wrong for the plugin, but the plugin is not asked
    assert _seen(found) == [("warning", 8, 9, "stages[1].stages[0]", NOT_CHECKED)]
    assert "my_pour" not in sys.modules
    assert registry.find("pour") is None


def test_the_environment_variable_trusts(plugin: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("TASKC_TRUST_PLUGINS", "1")
    [d] = validate_file(plugin / "bad.yaml", TASK.format(angle="-1"))
    assert d.message == "must be greater than 0, got -1"
    assert "my_pour" in sys.modules


def test_without_trust_the_rest_of_the_file_is_still_checked(plugin: Path) -> None:
    from taskc.compiler.validation import validate_task_file

    text = TASK.format(angle="1").replace("stages:\n", "start: readyy\nstages:\n", 1)
    text = text.replace("      - pour: pour\n", "      - pour: pour\n      - pour: pour\n")
    assert _seen(validate_task_file(plugin / "t.yaml", text, trust_plugins=False)) == [
        ("error", 4, 8, "start", "unknown named state 'readyy' (did you mean 'ready'?)"),
        ("warning", 9, 9, "stages[1].stages[0]", NOT_CHECKED),
        ("warning", 10, 9, "stages[1].stages[1]", NOT_CHECKED),
        (
            "error",
            10,
            15,
            "stages[1].stages[1]",
            "stage name 'pour' is already used by its sibling at line 9; give the stages of "
            "a container distinct names",
        ),
    ]


INTERFACES = """\
task: t
robot: panda
plugins: [my_pour]
stages:
  - current_state: start
  - pour: pour
  - fixed_state: goal
{extra}"""


def test_an_unchecked_stage_may_have_any_role(plugin: Path) -> None:
    """GEN ? GEN is valid if the plugin stage connects: no interface error is reported."""
    from taskc.compiler.validation import validate_task_file

    found = validate_task_file(plugin / "t.yaml", INTERFACES.format(extra=""), trust_plugins=False)
    assert [d.severity for d in found] == ["warning"]


def test_interface_errors_that_no_role_avoids_are_reported(plugin: Path) -> None:
    from taskc.compiler.validation import validate_task_file

    text = INTERFACES.format(extra="  - fixed_state: again\n")
    found = validate_task_file(plugin / "t.yaml", text, trust_plugins=False)
    errors = [(d.line, d.message) for d in found if d.severity == "error"]
    assert errors == [
        (
            8,
            "fixed_state 'again' resolved generator: start interface (←) cannot connect to "
            "the end interface (→) of the previous stage 'goal'; two generators in a row "
            "('goal', 'again') need a connect between them (in 't': GEN ? GEN GEN)",
        )
    ]


def test_show_draws_an_unchecked_stage_as_unknown(plugin: Path) -> None:
    from typer.testing import CliRunner

    from taskc.cli.app import app

    (plugin / "t.yaml").write_text(INTERFACES.format(extra=""))
    result = CliRunner().invoke(app, ["show", "--no-trust-plugins", str(plugin / "t.yaml")])
    assert result.exit_code == 0, result.output
    assert result.stdout.splitlines() == [
        "↕ t         serial",
        "├─ ↕ start  current_state",
        "├─ ? pour   pour  (not checked: its plugin was not imported)",
        "└─ ↕ goal   fixed_state",
        "",
        "interfaces: GEN ? GEN",
    ]
    assert "my_pour" not in sys.modules


def test_an_unchecked_task_cannot_be_compiled(plugin: Path) -> None:
    from taskc.compiler.build import compile_task
    from taskc.errors import ConfigError
    from taskc.spec import load_task

    loaded = load_task(plugin / "t.yaml", INTERFACES.format(extra=""), trust_plugins=False)
    with pytest.raises(ConfigError) as caught:
        compile_task(loaded)
    [d] = caught.value.diagnostics
    assert (d.line, d.column) == (6, 5)
    assert d.message == (
        "stage 'pour' of type 'pour' cannot be planned: it was not checked, because the task "
        "was loaded without trusting its plugins (load it with trust_plugins=True)"
    )
