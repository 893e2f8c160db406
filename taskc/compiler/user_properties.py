"""User properties: any key of ``properties:`` that is no built-in, typed by its first value.

MTC's PropertyMap holds values of any type; a property's type is fixed when it
is declared, and setting a value of another type is a type error. A task file
declares a user property by setting it: the first value (the task's
``properties:`` first, then containers in file order) fixes its type, and a
later value of another type is an error at that value. Numbers are one type
(``21`` and ``5.4`` may set the same property); so are mappings and lists each.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterator
from typing import Any

from taskc.errors import Diagnostic
from taskc.spec.properties import INHERITABLE, PropertiesSpec
from taskc.spec.validate import LoadedTask

__all__ = [
    "check_user_properties",
    "describe",
    "exposed_name",
    "type_name",
    "user_properties",
]

EXPOSE_KEY = "from_parent"
"""``{from_parent: NAME}``: a user property that is the parent's ``NAME`` (MTC exposeTo)."""


def exposed_name(value: Any) -> str | None:
    """``NAME`` of a ``{from_parent: NAME}`` value, else None."""
    if (
        isinstance(value, dict)
        and list(value) == [EXPOSE_KEY]
        and isinstance(value[EXPOSE_KEY], str)
    ):
        return str(value[EXPOSE_KEY])
    return None


def user_properties(props: PropertiesSpec | None) -> dict[str, Any]:
    """The user properties set in ``props`` (no built-in ones), by name."""
    if props is None:
        return {}
    return dict(props.model_extra or {})


def type_name(value: Any) -> str:
    """The type of a user property's value, as messages name it."""
    if isinstance(value, bool):
        return "boolean"
    if isinstance(value, int | float):
        return "number"
    if isinstance(value, str):
        return "string"
    if isinstance(value, list | tuple):
        return "list"
    if isinstance(value, dict):
        return "mapping"
    return "null" if value is None else type(value).__name__


def check_user_properties(task: LoadedTask) -> Iterator[Diagnostic]:
    """Each user property keeps the type of its first value; names near a built-in are hinted."""
    spec = task.spec
    holders: list[tuple[tuple[str | int, ...], PropertiesSpec | None]] = [((), spec.properties)]
    for path, stage in spec.walk():
        props = getattr(stage, "properties", None)
        if isinstance(props, PropertiesSpec):
            holders.append((path, props))
    first: dict[str, tuple[str, Diagnostic]] = {}
    for path, props in holders:
        for name, value in user_properties(props).items():
            where = (*path, "properties", name)
            source = exposed_name(value)
            if source is not None:
                if source not in first and source not in INHERITABLE:
                    known = ", ".join(sorted(first)) or "none"
                    yield task.diagnostic(
                        (*where, EXPOSE_KEY),
                        f"no property '{source}' is set above this one (user properties: {known})",
                    )
                elif source in first:
                    first.setdefault(name, first[source])
                continue
            kind = type_name(value)
            if kind == "null":
                yield task.diagnostic(where, f"user property '{name}' needs a value")
                continue
            if name not in first:
                first[name] = (kind, task.diagnostic(where, ""))
                near = difflib.get_close_matches(name, INHERITABLE, n=1, cutoff=0.8)
                if near:
                    yield task.diagnostic(
                        where,
                        f"'{name}' is a user property; did you mean the built-in '{near[0]}'?",
                        severity="warning",
                        key=True,
                    )
                continue
            kind0, at = first[name]
            if kind != kind0:
                yield task.diagnostic(
                    where,
                    f"user property '{name}' is a {kind0} (first set at line {at.line}), "
                    f"not a {kind}",
                )


def describe(properties: dict[str, Any]) -> str:
    """The user properties of one node for ``taskc show``: ``prop1=test, speed←prop4``."""
    parts = []
    for name, value in properties.items():
        if name in INHERITABLE:
            continue
        source = exposed_name(value)
        parts.append(f"{name}←{source}" if source is not None else f"{name}={_text(value)}")
    return ", ".join(parts)


def _text(value: Any) -> str:
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_text(v)}" for k, v in value.items()) + "}"
    if isinstance(value, list | tuple):
        return "[" + ", ".join(_text(v) for v in value) + "]"
    return f"{value:g}" if isinstance(value, float) else str(value)
