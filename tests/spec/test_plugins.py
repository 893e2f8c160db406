"""Stage types registered by plugins (``plugins:``) validate like built-in ones."""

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
    assert validate_file(plugin / "ok.yaml", TASK.format(angle="1.2")) == []
    [d] = validate_file(plugin / "bad.yaml", TASK.format(angle="-1"))
    assert (d.line, d.column, d.path) == (9, 16, "stages[1].stages[0].angle")
    assert d.message == "must be greater than 0, got -1"


def test_plugin_stage_errors_are_located_and_explained(plugin: Path) -> None:
    text = TASK.format(angle="1.2").replace("angle: 1.2", "angl: 1.2")
    assert [
        (d.line, d.column, d.path, d.message) for d in validate_file(plugin / "t.yaml", text)
    ] == [
        (8, 9, "stages[1].stages[0]", "missing required key 'angle'"),
        (9, 9, "stages[1].stages[0].angl", "unknown key 'angl' (did you mean 'angle'?)"),
    ]


def test_unregistering_restores_the_builtin_schema(plugin: Path) -> None:
    validate_file(plugin / "ok.yaml", TASK.format(angle="1.2"))
    registry.unregister("pour")
    [d] = validate_file(plugin / "x.yaml", TASK.replace("plugins: [my_pour]\n", ""))
    assert d.message.startswith("unknown stage type 'pour'")


def test_a_failing_plugin_is_a_diagnostic(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "broken_plugin.py").write_text("raise RuntimeError('boom')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    text = "task: t\nrobot: panda\nplugins: [broken_plugin]\nstages: [{noop: n}]\n"
    [d] = validate_file(tmp_path / "t.yaml", text)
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
