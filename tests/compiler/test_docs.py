"""Every YAML snippet of docs/task-language.md is a valid task (or a file one includes)."""

from __future__ import annotations

import re
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from taskc.compiler.reference import BEGIN, END, stage_reference
from taskc.compiler.validation import validate_task_file
from taskc.spec import registry
from taskc.spec.task import TaskSpec

DOC = Path(__file__).parents[2] / "docs" / "task-language.md"
BLOCK = re.compile(r"^```(yaml|python)\n(.*?)^```$", re.S | re.M)


def blocks() -> list[tuple[str, str]]:
    return BLOCK.findall(DOC.read_text(encoding="utf-8"))


def _file_name(text: str) -> str | None:
    first = text.splitlines()[0]
    return first.removeprefix("# file: ").strip() if first.startswith("# file: ") else None


TASKS = [text for kind, text in blocks() if kind == "yaml" and _file_name(text) is None]


@pytest.fixture
def snippets(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    for _, text in blocks():
        name = _file_name(text)
        if name is not None:
            (tmp_path / name).write_text(text, encoding="utf-8")
    monkeypatch.syspath_prepend(str(tmp_path))
    yield tmp_path
    registry.unregister("pour")
    sys.modules.pop("my_pour", None)


def test_there_are_snippets() -> None:
    assert len(TASKS) >= 10


@pytest.mark.parametrize("text", TASKS, ids=[t.split("\n")[0] for t in TASKS])
def test_snippet_is_valid(snippets: Path, text: str) -> None:
    path = snippets / "snippet.yaml"
    path.write_text(text, encoding="utf-8")
    assert [str(d) for d in validate_task_file(path, trust_plugins=True)] == []


def test_stage_reference_is_current() -> None:
    text = DOC.read_text(encoding="utf-8")
    section = text.partition(BEGIN)[2].partition(END)[0]
    assert section == f"\n\n{stage_reference()}\n", (
        "run: python -m taskc.compiler.reference " + str(DOC)
    )


def test_every_stage_type_and_top_level_key_is_documented() -> None:
    text = DOC.read_text(encoding="utf-8")
    for entry in registry.stage_types():
        if entry.builtin:
            assert f"### `{entry.yaml_type}`" in text
    for name, info in TaskSpec.model_fields.items():
        assert f"| `{info.alias or name}` |" in text


def test_show_output_in_the_doc_is_current() -> None:
    from typer.testing import CliRunner

    from taskc.cli.app import app

    text = DOC.read_text(encoding="utf-8")
    shown = re.search(r"^```text\n(↕ pick and place.*?)^```$", text, re.S | re.M)
    assert shown is not None
    task = DOC.parents[1] / "tasks" / "pick_place.yaml"
    result = CliRunner().invoke(app, ["show", str(task)])
    assert result.exit_code == 0
    assert shown.group(1) == result.stdout


def _snippet(first_line: str) -> str:
    return next(text for kind, text in blocks() if kind == "yaml" and text.startswith(first_line))


@pytest.mark.slow
def test_the_plugin_example_defines_its_stage_and_plans(snippets: Path) -> None:
    import taskc

    path = snippets / "pour.yaml"
    path.write_text(_snippet("task: pour\n"), encoding="utf-8")
    result = taskc.load(path).plan(seed=0)
    assert result.status == "solved"
    [motion] = result.solutions[0].motions
    assert motion.stage == "pour"
    column = motion.joint_names.index("panda_joint7")
    turned = motion.positions[-1, column] - motion.positions[0, column]
    assert turned == pytest.approx(1.2, abs=1e-6)
    assert taskc.check(result).valid


@pytest.mark.slow
def test_the_pick_and_place_templates_example_plans(snippets: Path) -> None:
    import taskc

    path = snippets / "templates.yaml"
    path.write_text(_snippet("task: pick and place with templates\n"), encoding="utf-8")
    result = taskc.load(path).plan(max_solutions=1, seed=0)
    assert result.status == "solved", result.failure
    assert taskc.check(result).valid
