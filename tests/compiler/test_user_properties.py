"""User properties (MTC's PropertyMap): any value, inherited, exposed, typed, read by plugins."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
from typer.testing import CliRunner

from taskc.cli.app import app
from taskc.compiler.build import compile_task
from taskc.compiler.validation import validate_task_file
from taskc.spec import load_task, registry

TASKS = Path(__file__).resolve().parents[2] / "tasks"

PLUGIN = '''
from typing import ClassVar
from pydantic import Field
from taskc.core.propagating import PropagatingEitherWay
from taskc.core.solution import SubTrajectory
from taskc.core.state import InterfaceState
from taskc.spec import registry
from taskc.spec.fields import Name
from taskc.spec.stages.base import NAME_DESCRIPTION, DirectedSpec


class ReportSpec(DirectedSpec):
    """Reports two user properties in its solution's comment."""

    TYPE: ClassVar[str] = "report"
    name: Name = Field(alias="report", description=NAME_DESCRIPTION)


class Report(PropagatingEitherWay):
    def compute_forward(self, start):
        text = f"prop1={self.properties['prop1']!r} speed={self.properties['speed']!r}"
        self.send_forward(start, InterfaceState(start.scene), SubTrajectory(cost=0.0, comment=text))


registry.register(
    registry.StageType("report", ReportSpec, "propagator", "my_report:Report", builtin=False)
)
'''

PLUGIN_TASK = """\
task: t
robot: panda
plugins: [my_report]
properties:
  prop1: test
  prop4: 5.4
stages:
  - current_state: start
  - serial: inner
    properties:
      speed: {from_parent: prop4}
    stages:
      - report: report
"""


@pytest.fixture
def plugin(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    (tmp_path / "my_report.py").write_text(PLUGIN)
    monkeypatch.syspath_prepend(str(tmp_path))
    yield tmp_path
    registry.unregister("report")
    sys.modules.pop("my_report", None)


def _planned(path: Path):
    compiled = compile_task(load_task(path, trust_plugins=True))
    assert compiled.task.plan()
    return compiled


def _stage(compiled, name: str):
    return next(s for s in compiled.stages.values() if s.name == name)


def test_a_plugin_stage_reads_inherited_and_exposed_user_properties(plugin: Path) -> None:
    task = plugin / "task.yaml"
    task.write_text(PLUGIN_TASK, encoding="utf-8")
    assert [d for d in validate_task_file(task, trust_plugins=True) if d.severity == "error"] == []
    compiled = _planned(task)
    (solution,) = _stage(compiled, "report").solutions
    assert solution.comment == "prop1='test' speed=5.4"


def test_the_properties_demo_passes_its_map_down_and_exposes_it() -> None:
    compiled = _planned(TASKS / "properties.yaml")
    leaf = _stage(compiled, "read the properties").properties
    assert leaf.get("prop1") == "test"
    assert leaf.get("prop2") == 21
    assert leaf.get("prop3") == {"frame": "world", "xyz": [1.0, 2.0, 3.0], "quat": [0, 0, 0, 1]}
    assert leaf.get("prop5") == 3
    other = _stage(compiled, "other").properties
    assert (other.get("prop2"), other.get("prop4"), other.get("prop4_alias")) == (21, 5.4, 5.4)


def test_show_lists_the_user_properties() -> None:
    result = CliRunner().invoke(app, ["show", str(TASKS / "properties.yaml")])
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert lines[0].endswith(
        "serial  properties: prop1=test, prop2=21, prop3={frame: world, xyz: [1, 2, 3], "
        "quat: [0, 0, 0, 1]}, prop4=5.4, prop5=3"
    )
    assert lines[2].endswith("serial  properties: prop2←prop2, prop4←prop4, prop4_alias←prop4")


@pytest.mark.parametrize(
    ("extra", "expected"),
    [
        (
            "      prop1: 3\n",
            "error: stages[1].properties.prop1: user property 'prop1' is a string "
            "(first set at line 5), not a number",
        ),
        (
            "      speed2: {from_parent: prop9}\n",
            "error: stages[1].properties.speed2.from_parent: no property 'prop9' is set above "
            "this one (user properties: prop1, prop4, speed)",
        ),
        (
            "      gruop: panda_arm\n",
            "warning: stages[1].properties.gruop: 'gruop' is a user property; did you mean "
            "the built-in 'group'?",
        ),
        ("      prop4: 7\n", None),  # a number again: the same type
    ],
)
def test_validate_types_user_properties_by_their_first_value(
    plugin: Path, extra: str, expected: str | None
) -> None:
    task = plugin / "task.yaml"
    text = PLUGIN_TASK.replace(
        "      speed: {from_parent: prop4}\n", f"      speed: {{from_parent: prop4}}\n{extra}"
    )
    task.write_text(text, encoding="utf-8")
    found = [
        f"{d.severity}: {d.path}: {d.message}" for d in validate_task_file(task, trust_plugins=True)
    ]
    assert found == ([] if expected is None else [expected])


def test_the_recording_holds_the_user_properties(tmp_path: Path) -> None:
    from taskc.record.rrd_reader import read_recording

    out = tmp_path / "out"
    args = ["plan", str(TASKS / "properties.yaml"), "--out", str(out)]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    summary = read_recording(out / "plan.rrd")
    root = summary.stage("")
    assert root is not None
    assert root.properties == {
        "prop1": "test",
        "prop2": 21,
        "prop3": {"frame": "world", "xyz": [1.0, 2.0, 3.0], "quat": [0, 0, 0, 1]},
        "prop4": 5.4,
        "prop5": 3,
    }
    other = summary.stage("other")
    assert other is not None and other.properties == {}
