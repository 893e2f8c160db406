"""Task parameters: ``parameters:`` with defaults, and ``$name`` references replaced by values.

A task file may declare named parameters with a default each; the type of a
parameter is the type of its default (a number, a string, a boolean, a list or
a mapping such as a pose). Any value of the task that is exactly ``$name`` is
replaced by that parameter's value, a default or an override given by the
caller (``taskc plan --param``, a sweep). A value starting with ``$$`` stands
for the literal text with one ``$`` less, so ``$$name`` is the string ``$name``.

Substitution runs on the loaded YAML tree (plain data and its source map),
after loading and before the schema. A substituted node keeps the mark of its
``$name`` reference, so a later error points at the reference; :meth:`Substitution.note`
adds where the value came from (``(from parameter 'x' at task.yaml:3:12)``).
"""

from __future__ import annotations

import copy
import re
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

from taskc.errors import Diagnostic, unknown_name
from taskc.spec.source import Mark, SourceMap, YamlPath, format_path

PARAMETERS_KEY = "parameters"
"""The top-level key that declares the parameters of a task."""

_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_REFERENCE = re.compile(r"\$([A-Za-z_][A-Za-z0-9_]*)")


def kind_of(value: Any) -> str | None:
    """The parameter type of a value: number, string, boolean, list, mapping (None: other)."""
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
    return None


_ARTICLE = {"number": "a number", "string": "a string", "boolean": "a boolean"}


def _a(kind: str | None) -> str:
    if kind is None:
        return "nothing (null)"
    return _ARTICLE.get(kind, f"a {kind}")


def show(value: Any) -> str:
    """A value as a message shows it: ``'abc'``, ``0.5``, ``true``, ``a list``."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, str):
        return f"'{value}'" if len(value) <= 40 else f"'{value[:37]}...'"
    if isinstance(value, int | float):
        return repr(value)
    return "a list" if isinstance(value, list | tuple) else "a mapping"


@dataclass(frozen=True)
class Parameter:
    """A declared parameter: its name, its default (whose type it takes) and where it is.

    Attributes:
        name: The name, referenced as ``$name``.
        default: The default value.
        mark: Where the default is written.
    """

    name: str
    default: Any
    mark: Mark

    @property
    def kind(self) -> str:
        """The parameter's type: that of its default."""
        return kind_of(self.default) or "value"

    def type_error(self, value: Any, *, at_default: bool = False) -> str | None:
        """Why ``value`` cannot be this parameter's value (None when it can).

        Args:
            value: The proposed value.
            at_default: The message is shown at the default (so it does not repeat where).
        """
        if kind_of(value) == self.kind:
            return None
        where = "" if at_default else f" at {self.mark}"
        return (
            f"expected {_a(self.kind)} (the type of the default {show(self.default)}{where}), "
            f"got {show(value)}"
        )


@dataclass
class Substitution:
    """The task data with every reference replaced, and where each value came from.

    Attributes:
        data: The document with ``$name`` references replaced (and ``$$`` unescaped).
        parameters: The declared parameters, by name, in file order.
        values: The value of every parameter: the default or the override.
        sites: The YAML path of every replaced node and the parameter it holds.
        origins: Where each parameter's value comes from (its default's mark or the override).
        diagnostics: Every problem found (unknown references, bad overrides, unused ones).
    """

    data: Any
    parameters: dict[str, Parameter] = field(default_factory=dict)
    values: dict[str, Any] = field(default_factory=dict)
    sites: dict[YamlPath, str] = field(default_factory=dict)
    origins: dict[str, str] = field(default_factory=dict)
    diagnostics: list[Diagnostic] = field(default_factory=list)

    def note(self, diagnostic: Diagnostic) -> Diagnostic:
        """``diagnostic`` with the origin of the parameter value it is about, if any.

        A diagnostic at (or inside) a substituted node gets
        ``(from parameter 'NAME' at FILE:LINE:COL)`` appended.
        """
        for path, name in self.sites.items():
            text = format_path(path)
            if diagnostic.path == text or diagnostic.path.startswith((text + ".", text + "[")):
                origin = self.origins.get(name, "")
                where = f" {origin}" if origin else ""
                return replace(
                    diagnostic, message=f"{diagnostic.message} (from parameter '{name}'{where})"
                )
        return diagnostic


def declared_parameters(
    data: Any, marks: SourceMap
) -> tuple[dict[str, Parameter], list[Diagnostic]]:
    """The parameters a loaded task declares, and the problems of the declaration.

    Args:
        data: The loaded document.
        marks: Its source map.

    Returns:
        The parameters by name (file order) and the diagnostics.
    """
    if not isinstance(data, dict) or PARAMETERS_KEY not in data:
        return {}, []
    block = data[PARAMETERS_KEY]
    root: YamlPath = (PARAMETERS_KEY,)
    if block is None:
        return {}, []
    if not isinstance(block, dict):
        return {}, [
            _at(
                marks,
                root,
                "parameters: must be a mapping of names to defaults, e.g. {object_x: 0.5}",
            )
        ]
    found: dict[str, Parameter] = {}
    problems: list[Diagnostic] = []
    for name, default in block.items():
        path = (*root, name)
        if not _NAME.fullmatch(name):
            problems.append(
                _at(
                    marks,
                    path,
                    f"'{name}' is not a parameter name: use letters, digits and "
                    "'_', not starting with a digit",
                    key=True,
                )
            )
            continue
        if default is None or kind_of(default) is None:
            problems.append(
                _at(
                    marks,
                    path,
                    f"parameter '{name}' needs a default value: a number, string, "
                    "boolean, list or mapping (its type is the parameter's type)",
                )
            )
            continue
        if isinstance(default, str) and _REFERENCE.fullmatch(default):
            problems.append(
                _at(
                    marks,
                    path,
                    f"the default of '{name}' cannot reference a parameter "
                    f"('{default}'); write the value itself",
                )
            )
            continue
        found[name] = Parameter(name, default, marks.locate(path))
    return found, problems


def apply_parameters(
    data: Any,
    marks: SourceMap,
    overrides: Mapping[str, Any] | None = None,
    *,
    origins: Mapping[str, str] | None = None,
) -> Substitution:
    """Replace every ``$name`` of a loaded task by its parameter's value.

    Args:
        data: The loaded document (left unchanged).
        marks: Its source map; substituted nodes keep the marks of their references.
        overrides: Values replacing defaults, by parameter name.
        origins: Where each override comes from, as a message shows it (e.g.
            ``"given by --param object_x"``); default ``"given as an override"``.

    Returns:
        The substituted data, the values used and every diagnostic found.
    """
    parameters, diagnostics = declared_parameters(data, marks)
    result = Substitution(data=data, parameters=parameters, diagnostics=diagnostics)
    result.values = {name: p.default for name, p in parameters.items()}
    result.origins = {name: f"at {p.mark}" for name, p in parameters.items()}
    declared_ok = not diagnostics
    for name, value in (overrides or {}).items():
        origin = (origins or {}).get(name, "given as an override")
        if name not in parameters:
            if declared_ok:
                message = unknown_name("parameter", name, parameters)
                result.diagnostics.append(
                    _at(
                        marks,
                        (PARAMETERS_KEY,) if parameters else (),
                        f"cannot set parameter '{name}' ({origin}): {message}",
                        key=True,
                    )
                )
            continue
        problem = parameters[name].type_error(value, at_default=True)
        if problem is not None:
            result.diagnostics.append(
                _at(marks, (PARAMETERS_KEY, name), f"parameter '{name}' {origin}: {problem}")
            )
            continue
        result.values[name] = value
        result.origins[name] = origin
    if not isinstance(data, dict):
        return result
    used: set[str] = set()
    walker = _Walker(result, marks, used, report_unknown=declared_ok)
    result.data = {
        key: value if key == PARAMETERS_KEY else walker.walk(value, (key,))
        for key, value in data.items()
    }
    for name in parameters:
        if name not in used:
            result.diagnostics.append(
                _at(
                    marks,
                    (PARAMETERS_KEY, name),
                    f"parameter '{name}' is not used: no value of the task is '${name}'",
                    severity="warning",
                    key=True,
                )
            )
    return result


@dataclass
class _Walker:
    """Copies a loaded tree, replacing references and unescaping ``$$``."""

    result: Substitution
    marks: SourceMap
    used: set[str]
    report_unknown: bool

    def walk(self, value: Any, path: YamlPath) -> Any:
        if isinstance(value, dict):
            return {k: self.walk(v, (*path, k)) for k, v in value.items()}
        if isinstance(value, list):
            return [self.walk(v, (*path, i)) for i, v in enumerate(value)]
        if not isinstance(value, str) or not value.startswith("$"):
            return value
        if value.startswith("$$"):
            return value[1:]
        match = _REFERENCE.fullmatch(value)
        if match is None:
            return value
        name = match.group(1)
        if name not in self.result.values:
            if self.report_unknown:
                self.result.diagnostics.append(self._unknown(name, path))
            return value
        self.used.add(name)
        self.result.sites[path] = name
        return copy.deepcopy(self.result.values[name])

    def _unknown(self, name: str, path: YamlPath) -> Diagnostic:
        declared = self.result.parameters
        if not declared:
            message = (
                f"'${name}' names no parameter: declare it under '{PARAMETERS_KEY}:' with a "
                f"default (or write '$${name}' for the text '${name}')"
            )
        else:
            message = (
                f"'${name}': {unknown_name('parameter', name, declared)}; declare it under "
                f"'{PARAMETERS_KEY}:' (or write '$${name}' for the text '${name}')"
            )
        return _at(self.marks, path, message)


def _at(
    marks: SourceMap,
    path: YamlPath,
    message: str,
    *,
    severity: str = "error",
    key: bool = False,
) -> Diagnostic:
    mark = marks.locate(path, key=key)
    return Diagnostic(
        mark.file,
        mark.line,
        mark.column,
        format_path(path),
        message,
        "warning" if severity == "warning" else "error",
    )


def parse_assignment(text: str) -> tuple[str, Any]:
    """Split a ``NAME=VALUE`` command-line assignment; VALUE is read as YAML (1.2 core).

    Args:
        text: For example ``object_x=0.45`` or ``pose={xyz: [0.5, 0, 0.1]}``.

    Returns:
        The name and the value.

    Raises:
        ValueError: With a message naming the problem and the expected form.
    """
    from taskc.spec.loader import load_yaml

    name, sep, raw = text.partition("=")
    name = name.strip()
    if not sep or not _NAME.fullmatch(name):
        raise ValueError(f"'{text}' is not NAME=VALUE (e.g. object_x=0.45; VALUE is read as YAML)")
    document = load_yaml(f"--param {name}", text=raw)
    if not document.ok:
        problem = document.diagnostics[0].message
        raise ValueError(f"{name}: the value '{raw}' is not valid YAML: {problem}")
    return name, document.data
