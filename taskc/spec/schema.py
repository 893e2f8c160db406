"""The JSON Schema of task files, generated from the pydantic models (``taskc schema``)."""

from __future__ import annotations

import functools
import json
from typing import Any

from taskc.spec import registry
from taskc.spec.costs import PARAMETERLESS
from taskc.spec.task import TaskSpec

SCHEMA_ID = "https://taskc.dev/schemas/task.schema.json"
"""The ``$id`` of the schema (editors match on the file, not on this URL)."""

_INCLUDE = {
    "type": "object",
    "description": "The content of another YAML file, relative to this one.",
    "properties": {"include": {"type": "string", "description": "Path of the included file."}},
    "required": ["include"],
    "additionalProperties": False,
}
_SCENE_FILE = {
    "type": "string",
    "pattern": r"\.ya?ml$",
    "description": "Path of a scene file, relative to this file.",
}


def _ref(name: str) -> dict[str, str]:
    return {"$ref": f"#/$defs/{name}"}


def _rewrite(node: Any, stage_refs: list[dict[str, str]], defs: dict[str, Any]) -> Any:
    """Share the stage union as ``$defs/Stage``; accept includes and bare cost-term names."""
    if isinstance(node, list):
        return [_rewrite(item, stage_refs, defs) for item in node]
    if not isinstance(node, dict):
        return node
    if node.get("oneOf") == stage_refs:
        rest = {k: v for k, v in node.items() if k != "oneOf"}
        return {**rest, "anyOf": [_ref("Stage"), _ref("Include")]}
    out = {key: _rewrite(value, stage_refs, defs) for key, value in node.items()}
    one_of = out.get("oneOf")
    if isinstance(one_of, list) and _ref("PathLength") in one_of:
        out["oneOf"] = [{"enum": list(PARAMETERLESS), "type": "string"}, *one_of]
    return out


def _with_scene_file(prop: dict[str, Any]) -> dict[str, Any]:
    """A ``scene`` property that also accepts the path of a scene file."""
    options = prop.pop("anyOf", None) or [{"$ref": prop.pop("$ref")}]
    return {**prop, "anyOf": [*options, _SCENE_FILE]}


def task_schema() -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of a task file (a fresh copy each call)."""
    return json.loads(_schema_json())


@functools.cache
def _schema_json() -> str:
    return json.dumps(_build())


def _build() -> dict[str, Any]:
    raw = TaskSpec.model_json_schema(by_alias=True)
    defs: dict[str, Any] = raw.pop("$defs")
    stage_refs = [_ref(entry.params.__name__) for entry in registry.stage_types()]
    body = _rewrite(raw, stage_refs, defs)
    new_defs = {name: _rewrite(value, stage_refs, defs) for name, value in sorted(defs.items())}
    new_defs["Stage"] = {
        "description": "A stage: a mapping whose first key is its type, holding its name.",
        "oneOf": stage_refs,
    }
    new_defs["Include"] = _INCLUDE
    body["properties"]["scene"] = _with_scene_file(body["properties"]["scene"])
    body["patternProperties"] = {
        "^x-": {"description": "Ignored: a place for YAML anchors (&name) to reuse with *name."}
    }
    fixed = new_defs["FixedStateSpec"]["properties"]
    fixed["scene"] = _with_scene_file(fixed["scene"])
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": SCHEMA_ID,
        **body,
        "title": "taskc task file",
        "$defs": new_defs,
    }


def schema_text() -> str:
    """The schema as written to ``schemas/task.schema.json`` (sorted-free, 2-space indent)."""
    return json.dumps(task_schema(), indent=2, ensure_ascii=False) + "\n"
