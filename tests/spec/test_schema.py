"""The JSON Schema: schemas/task.schema.json is fresh, valid, and what `taskc schema` prints."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from taskc.cli.app import app
from taskc.spec import registry
from taskc.spec.schema import schema_text, task_schema

SCHEMA_FILE = Path(__file__).parents[2] / "schemas" / "task.schema.json"


def test_schema_file_is_fresh() -> None:
    assert SCHEMA_FILE.read_text(encoding="utf-8") == schema_text(), (
        "schemas/task.schema.json is stale: run `taskc schema -o schemas/task.schema.json`"
    )


def test_schema_is_valid_draft_2020_12() -> None:
    jsonschema = pytest.importorskip("jsonschema")
    jsonschema.Draft202012Validator.check_schema(task_schema())


def test_every_stage_type_and_field_is_documented() -> None:
    defs = task_schema()["$defs"]
    refs = {r["$ref"].rsplit("/", 1)[-1] for r in defs["Stage"]["oneOf"]}
    assert refs == {e.params.__name__ for e in registry.stage_types()}
    for name, node in defs.items():
        for key, prop in node.get("properties", {}).items():
            assert prop.get("description"), f"{name}.{key} has no description"


def test_cli_prints_the_schema_file(tmp_path: Path) -> None:
    result = CliRunner().invoke(app, ["schema"])
    assert result.exit_code == 0
    assert result.stdout == SCHEMA_FILE.read_text(encoding="utf-8")
    out = tmp_path / "s.json"
    assert CliRunner().invoke(app, ["schema", "-o", str(out)]).exit_code == 0
    assert json.loads(out.read_text()) == task_schema()
