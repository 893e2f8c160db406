"""A human-readable reference of stage types, from the registry and the JSON Schema."""

from __future__ import annotations

import inspect
import json
from dataclasses import dataclass
from typing import Any

from taskc.spec import registry
from taskc.spec.schema import task_schema

_FRIENDLY = {
    "Stage": "stage",
    "Include": "{include: FILE}",
    "SceneSpec": "scene",
    "Pose": "pose {frame, xyz, rpy|quat}",
    "Transform": "transform {xyz, rpy|quat}",
    "IkFrameSpec": "{link, xyz, rpy|quat}",
    "Direction": "direction {frame, linear, angular} | {joints}",
    "JointState": "{joints: {name: value}}",
    "PathConstraints": "constraints {orientation, position, joint}",
    "PropertiesSpec": "properties",
    "OmplPlanner": "{ompl: PLANNER, ...}",
    "CartesianPlanner": "{cartesian: {...}}",
    "JointInterpolationPlanner": "{joint_interpolation: {...}}",
    "MultiPlanner": "{multi: [PLANNER, ...]}",
    "PathLength": "{path_length: {...}}",
    "TrajectoryDuration": "{trajectory_duration: null}",
    "LinkMotion": "{link_motion: LINK}",
    "LinkRotation": "{link_rotation: LINK}",
    "DistanceToReference": "{distance_to_reference: {...}}",
    "Clearance": "{clearance: {...}}",
    "Constant": "{constant: NUMBER}",
}


@dataclass(frozen=True)
class KeyDoc:
    """One key of a stage type, as ``taskc stages TYPE`` shows it."""

    key: str
    type: str
    required: bool
    default: str | None
    description: str
    inherited: bool = False
    """True for an inheritable property: when not set, it comes from ``properties:``."""


def _type_of(node: dict[str, Any]) -> str:
    """A short, readable rendering of a JSON Schema node's type."""
    if "$ref" in node:
        name = node["$ref"].rsplit("/", 1)[-1]
        return _FRIENDLY.get(name, name.removesuffix("Spec"))
    if "enum" in node:
        return " | ".join(json.dumps(v) if not isinstance(v, str) else v for v in node["enum"])
    for combo in ("anyOf", "oneOf"):
        if combo in node:
            parts = [_type_of(n) for n in node[combo] if n.get("type") != "null"]
            return " | ".join(dict.fromkeys(parts))
    kind = node.get("type")
    if kind == "array":
        item = _type_of(node.get("items", {}))
        low, high = node.get("minItems"), node.get("maxItems")
        if low is not None and low == high:
            return f"[{low} × {item}]"
        return f"list of {item}"
    if kind == "object":
        extra = node.get("additionalProperties")
        if isinstance(extra, dict):
            return f"{{name: {_type_of(extra)}}}"
        return "mapping"
    if kind == "number":
        if "exclusiveMinimum" in node:
            return f"number > {node['exclusiveMinimum']:g}"
        if "minimum" in node:
            low = node["minimum"]
            return (
                f"number ≥ {low:g}"
                if "maximum" not in node
                else f"number in [{low:g}, {node['maximum']:g}]"
            )
        return "number"
    if kind == "integer":
        return f"integer ≥ {node['minimum']}" if "minimum" in node else "integer"
    if kind == "string":
        return "string"
    if kind == "boolean":
        return "boolean"
    if kind == "null":
        return "null"
    return "any"


def stage_keys(yaml_type: str) -> list[KeyDoc]:
    """The keys of a stage type with their types, defaults and descriptions.

    Args:
        yaml_type: A registered stage type.

    Returns:
        One entry per key, the type key first.

    Raises:
        KeyError: If the type is not registered (the message suggests the closest).
    """
    entry = registry.get(yaml_type)
    schema = task_schema()["$defs"][entry.params.__name__]
    required = set(schema.get("required", ()))
    docs = []
    for key, node in schema["properties"].items():
        default = json.dumps(node["default"]) if "default" in node else None
        if key in entry.params.INHERITED_DEFAULTS:
            default = json.dumps(entry.params.default(key))
        docs.append(
            KeyDoc(
                key,
                _type_of(node),
                key in required,
                default,
                node.get("description", ""),
                key in entry.reads,
            )
        )
    return docs


def default_text(doc: KeyDoc) -> str:
    """How a key's default reads in the references: ``required``, ``inherited, default 1``...

    An empty string for an optional key without a default.
    """
    if doc.required:
        return "required"
    default = None if doc.default in (None, "null") else doc.default
    if doc.inherited:
        return "inherited" + (f", default {default}" if default is not None else "")
    return "" if default is None else f"default {default}"


def stage_summary_table() -> list[tuple[str, str, str]]:
    """``(yaml type, role, summary)`` for every registered stage type."""
    return [(e.yaml_type, e.role, e.summary) for e in registry.stage_types()]


def stage_text(yaml_type: str) -> str:
    """The full reference of one stage type, as plain text."""
    entry = registry.get(yaml_type)
    lines = [f"{entry.yaml_type}  ({entry.role})", ""]
    lines += [
        f"  {line}" if line else "" for line in (inspect.getdoc(entry.params) or "").splitlines()
    ]
    lines.append("")
    if entry.reads:
        inherited = ", ".join(sorted(entry.reads))
        lines.append(f"  inherits from properties: {inherited}")
    if entry.implementation:
        lines.append(f"  implemented by: {entry.implementation}")
    lines += ["", "  keys:"]
    for doc in stage_keys(yaml_type):
        flag = default_text(doc) or "optional"
        lines.append(f"    {doc.key}: {doc.type}" + (f"  [{flag}]" if flag else ""))
        if doc.description:
            lines.append(f"        {doc.description}")
    return "\n".join(lines) + "\n"
