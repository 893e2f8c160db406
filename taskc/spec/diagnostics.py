"""Translation of pydantic validation errors into located, actionable diagnostics."""

from __future__ import annotations

import re
import types
import typing
from collections.abc import Iterable, Sequence
from typing import Any

from pydantic import BaseModel, Tag, ValidationError
from pydantic_core import ErrorDetails

from taskc.errors import Diagnostic, closest, unknown_name
from taskc.spec import registry
from taskc.spec.costs import COST_TERMS, PARAMETERLESS
from taskc.spec.fields import TAGS
from taskc.spec.planners import PLANNER_KINDS
from taskc.spec.properties import PropertiesSpec
from taskc.spec.source import SourceMap, YamlPath, format_path


class Unquoted:
    """A bad input that a message names by its kind only: it came from an included file.

    Included files may hold secrets (``include: env.yaml``), so their values are
    never echoed: ``expected a number, got a string (from an included file)``.
    """

    def __init__(self, value: Any) -> None:
        self.kind = describe(value) if isinstance(value, dict | list | tuple) else _kind(value)

    def __str__(self) -> str:
        return f"{self.kind} (from an included file)"


def _kind(value: Any) -> str:
    if isinstance(value, bool):
        return "true or false"
    if value is None:
        return "nothing (null)"
    if isinstance(value, int | float):
        return "a number"
    return "a string" if isinstance(value, str) else type(value).__name__


def describe(value: Any) -> str:
    """How a bad input is shown in a message: ``'abc'``, ``12``, ``true``, ``a mapping``.

    A string is cut to 40 characters; an :class:`Unquoted` input shows only its kind.
    """
    if isinstance(value, Unquoted):
        return str(value)
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "nothing (null)"
    if isinstance(value, str):
        shown = value if len(value) <= 40 else value[:37] + "..."
        return f"'{shown}'"
    if isinstance(value, int | float):
        return repr(value)
    if isinstance(value, dict):
        return "a mapping" if value else "an empty mapping"
    if isinstance(value, list | tuple):
        return "a list"
    return type(value).__name__


def yaml_path_of(loc: Sequence[int | str]) -> YamlPath:
    """The YAML path of a pydantic error location (union tags removed)."""
    return tuple(p for p in loc if not (isinstance(p, str) and p in TAGS))


# -- finding the model at a location, for the valid keys of unknown-key errors -------------


def _unwrap(tp: Any) -> Any:
    while typing.get_origin(tp) is typing.Annotated:
        tp = typing.get_args(tp)[0]
    return tp


def _members(tp: Any) -> list[Any]:
    """The members of a union, nested unions flattened (a member keeps its Tag)."""
    origin = typing.get_origin(tp)
    if origin is not typing.Union and origin is not types.UnionType:
        return [tp]
    out: list[Any] = []
    for member in typing.get_args(tp):
        inner = _unwrap(member)
        if _tag_of(member) is None and len(_members(inner)) > 1:
            out.extend(_members(inner))
        else:
            out.append(member)
    return out


def _tag_of(tp: Any) -> str | None:
    if typing.get_origin(tp) is typing.Annotated:
        for meta in tp.__metadata__:
            if isinstance(meta, Tag):
                return meta.tag
    return None


def _step(tp: Any, part: int | str) -> tuple[Any, bool]:
    """Follow one location element from type ``tp``: (next type, consumed the element)."""
    tp = _unwrap(tp)
    members = _members(tp)
    if len(members) > 1:
        if isinstance(part, str) and part in TAGS:
            for member in members:
                if _tag_of(member) == part:
                    return member, True
            return None, True
        non_null = [m for m in members if m is not type(None)]
        return (non_null[0], False) if len(non_null) == 1 else (None, True)
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        for name, info in tp.model_fields.items():
            if part in (name, info.alias):
                return info.annotation, True
        return None, True
    origin = typing.get_origin(tp)
    if origin in (tuple, list) and isinstance(part, int):
        return typing.get_args(tp)[0], True
    if origin is dict and isinstance(part, str):
        return typing.get_args(tp)[1], True
    return None, True


def model_at(root: type[BaseModel], loc: Sequence[int | str]) -> type[BaseModel] | None:
    """The model class that validates the node at a pydantic location, if any."""
    tp: Any = root
    parts = list(loc)
    while parts:
        tp, consumed = _step(tp, parts[0])
        if tp is None:
            return None
        if consumed:
            parts.pop(0)
    for _ in range(8):  # unwrap to the model itself (Optional, Annotated)
        tp = _unwrap(tp)
        if isinstance(tp, type) and issubclass(tp, BaseModel):
            return tp
        non_null = [m for m in _members(tp) if m is not type(None)]
        if len(non_null) != 1:
            return None
        tp = non_null[0]
    return None


def valid_keys(model: type[BaseModel]) -> list[str]:
    """The keys a model accepts, as written in YAML (a stage's type key excluded)."""
    keys = [info.alias or name for name, info in model.model_fields.items()]
    stage_type = getattr(model, "TYPE", "")
    return [k for k in keys if k != stage_type]


# -- messages ----------------------------------------------------------------------------------

_SIMPLE = {
    "float_type": "expected a number, got {input}",
    "float_parsing": "expected a number, got {input}",
    "finite_number": "expected a finite number, got {input}",
    "int_type": "expected an integer, got {input}",
    "int_parsing": "expected an integer, got {input}",
    "int_from_float": "expected an integer, got {input}",
    "bool_type": "expected true or false, got {input}",
    "bool_parsing": "expected true or false, got {input}",
    "string_type": "expected a string, got {input}",
    "dict_type": "expected a mapping, got {input}",
    "model_type": "expected a mapping, got {input}",
    "model_attributes_type": "expected a mapping, got {input}",
    "tuple_type": "expected a list, got {input}",
    "list_type": "expected a list, got {input}",
    "none_required": "takes no value, got {input}",
    "string_too_short": "must not be empty",
}


def simple_message(error: ErrorDetails) -> str | None:
    """The message of a scalar type error (``expected a number, got 'yes'``), if it is one."""
    template = _SIMPLE.get(error["type"])
    return None if template is None else template.format(input=describe(error["input"]))


def _stage_message(value: Any) -> tuple[str, bool]:
    """Message for an input that is not a stage, and whether it points at the first key."""
    if not isinstance(value, dict):
        return (
            "expected a stage: a mapping whose first key is its type, e.g. '- move_to: NAME', "
            f"got {describe(value)}",
            False,
        )
    if not value:
        return "empty stage: its first key must be the stage type, e.g. 'move_to: NAME'", False
    first = next(iter(value))
    known = [k for k in value if isinstance(k, str) and registry.find(k) is not None]
    if known:
        return f"the stage type must be the first key: put '{known[0]}' before '{first}'", True
    return unknown_name("stage type", str(first), registry.type_names()), True


def _keyed_message(kind: str, value: Any, names: Iterable[str], expected: str) -> tuple[str, bool]:
    if isinstance(value, dict) and value:
        return unknown_name(kind, str(next(iter(value))), names), True
    return f"expected {expected}, got {describe(value)}", False


def _cost_message(value: Any) -> tuple[str, bool]:
    if isinstance(value, str):
        if value in COST_TERMS:
            return f"cost term '{value}' needs a value, e.g. {{{value}: ...}}", False
        return unknown_name("cost term", value, COST_TERMS), False
    return _keyed_message(
        "cost term", value, COST_TERMS, f"a cost term ({', '.join(PARAMETERLESS)} or {{TERM: ...}})"
    )


def _literal_message(error: ErrorDetails) -> str:
    expected = str(error.get("ctx", {}).get("expected", ""))
    value = error["input"]
    message = f"expected {expected}, got {describe(value)}"
    if isinstance(value, str):
        guess = closest(value, re.findall(r"'([^']*)'", expected))
        if guess is not None:
            message += f" (did you mean '{guess}'?)"
    return message


def _bound_message(error: ErrorDetails) -> str:
    ctx = error.get("ctx", {})
    value = describe(error["input"])
    kind = error["type"]
    if kind == "greater_than":
        return f"must be greater than {_num(ctx.get('gt'))}, got {value}"
    if kind == "greater_than_equal":
        return f"must be at least {_num(ctx.get('ge'))}, got {value}"
    if kind == "less_than":
        return f"must be less than {_num(ctx.get('lt'))}, got {value}"
    return f"must be at most {_num(ctx.get('le'))}, got {value}"


def _num(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def _length_message(error: ErrorDetails) -> str:
    ctx = error.get("ctx", {})
    one, many = ("entry", "entries") if ctx.get("field_type") == "Dictionary" else ("item", "items")
    actual = ctx.get("actual_length")
    if error["type"] == "too_short":
        low = ctx.get("min_length")
        if actual == 0:
            return f"must not be empty (expected at least {low} {one if low == 1 else many})"
        return f"expected at least {low} {many}, got {actual}"
    items = many
    return f"expected at most {ctx.get('max_length')} {items}, got {actual}"


def _translate(
    error: ErrorDetails, root: type[BaseModel], offset: int = 0
) -> tuple[YamlPath, str, str] | None:
    """(path, message, where) for one error; ``where`` is value, key or first-key.

    ``root`` validates the node at ``loc[:offset]`` (a plugin stage's model).
    """
    loc = error["loc"]
    path = yaml_path_of(loc)
    kind = error["type"]
    value = error["input"]
    if kind == "extra_forbidden":
        model = model_at(root, loc[offset:-1])
        name = str(path[-1]) if path else ""
        what = "property" if model is PropertiesSpec else "key"
        if model is None:
            return path, f"unknown key '{name}'", "key"
        return path, unknown_name(what, name, valid_keys(model)), "key"
    if kind == "missing":
        missing = str(path[-1]) if path else ""
        return path[:-1], f"missing required key '{missing}'", "value"
    if kind == "taskc":
        ctx = error.get("ctx", {})
        at = ctx.get("at")
        return (*path, at) if at else path, str(ctx.get("message", error["msg"])), "value"
    if kind == "stage_type":
        message, on_key = _stage_message(value)
        return path, message, "first-key" if on_key else "value"
    if kind == "cost_term":
        message, on_key = _cost_message(value)
        return path, message, "first-key" if on_key else "value"
    if kind == "planner_kind":
        message, on_key = _keyed_message(
            "planner kind", value, PLANNER_KINDS, "a planner definition, e.g. {ompl: RRTConnect}"
        )
        return path, message, "first-key" if on_key else "value"
    if kind in ("planner_ref", "goal_type", "robot_state_type", "ik_frame_type", "distance_type"):
        return path, f"expected {error['msg']}, got {describe(value)}", "value"
    if kind == "one_or_many":
        return path, f"expected {error['msg']}, got {describe(value)}", "value"
    if kind == "literal_error":
        return path, _literal_message(error), "value"
    if kind in ("greater_than", "greater_than_equal", "less_than", "less_than_equal"):
        return path, _bound_message(error), "value"
    if kind in ("too_short", "too_long"):
        return path, _length_message(error), "value"
    if kind in _SIMPLE:
        return path, _SIMPLE[kind].format(input=describe(value)), "value"
    return path, error["msg"], "value"


def _expand(
    details: list[ErrorDetails], root: type[BaseModel]
) -> list[tuple[ErrorDetails, type[BaseModel], int]]:
    """The errors with those of plugin stages inlined: (error, model of its loc, loc offset)."""
    out: list[tuple[ErrorDetails, type[BaseModel], int]] = []
    for e in details:
        if e["type"] != "plugin_stage":
            out.append((e, root, 0))
            continue
        ctx = e.get("ctx", {})
        entry = registry.get(str(ctx.get("stage_type")))
        prefix = tuple(e["loc"])
        for inner in ctx.get("errors", ()):
            full: ErrorDetails = {**inner, "loc": (*prefix, *inner["loc"])}  # type: ignore[typeddict-item]
            out.append((full, entry.params, len(prefix)))
    return out


def from_validation_error(
    error: ValidationError, marks: SourceMap, root: type[BaseModel]
) -> list[Diagnostic]:
    """Every error of a pydantic validation as a located diagnostic.

    Args:
        error: The validation error of ``root.model_validate(data)``.
        marks: The source map of the data.
        root: The model that was validated.

    Returns:
        One diagnostic per distinct problem, in file order.
    """
    details = _expand(error.errors(include_url=False), root)
    failed = [yaml_path_of(e["loc"]) for e, _, _ in details]
    out: list[Diagnostic] = []
    for e, model, offset in details:
        path = yaml_path_of(e["loc"])
        if marks.locate(path).file != marks.file:
            e = {**e, "input": Unquoted(e["input"])}
        # A list whose items failed also reports "too short": drop that echo.
        if e["type"] == "too_short" and any(
            len(p) > len(path) and p[: len(path)] == path for p in failed
        ):
            continue
        translated = _translate(e, model, offset)
        if translated is None:
            continue
        where_path, message, where = translated
        if where == "key":
            mark = marks.locate(where_path, key=True)
        elif where == "first-key":
            first = next(iter(marks.children(where_path)), None)
            mark = marks.locate(first, key=True) if first is not None else marks.locate(where_path)
        else:
            mark = marks.locate(where_path)
        out.append(Diagnostic(mark.file, mark.line, mark.column, format_path(where_path), message))
    return sort_diagnostics(out)


def sort_diagnostics(diagnostics: Iterable[Diagnostic]) -> list[Diagnostic]:
    """Distinct diagnostics in file, line, column order."""
    unique = dict.fromkeys(diagnostics)
    return sorted(unique, key=lambda d: (d.file, d.line, d.column, d.path, d.message))
