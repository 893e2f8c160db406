"""Loading and validating task files: YAML, schema, then the registered semantic checks.

Later passes (robot names, interface directions) hook in with
:func:`register_check`: a check receives the :class:`LoadedTask` and returns
diagnostics located with :meth:`LoadedTask.diagnostic`, so every error of every
pass reads ``FILE:LINE:COL: error: <yaml path>: <message>``.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from pydantic import ValidationError

from taskc.errors import ConfigError, Diagnostic, Severity
from taskc.spec.diagnostics import from_validation_error, sort_diagnostics
from taskc.spec.loader import load_yaml
from taskc.spec.parameters import Substitution, apply_parameters
from taskc.spec.source import Mark, SourceMap, YamlPath, format_path
from taskc.spec.task import _MODULE_PATH, TaskSpec, assign_paths, unchecked_types
from taskc.spec.trust import ENTRY_POINT_GROUP, declared_entry_points, plugins_trusted


@dataclass(frozen=True)
class LoadedTask:
    """A task file that passed the schema: the spec, the marks of its nodes, its file.

    Attributes:
        spec: The validated task; every stage spec knows its ``yaml_path``.
        marks: Where every node of the file (and its includes) is written.
        file: The path as the user gave it.
        root: The directory includes (and a robot config given as a path) must stay in.
        parameters: The value of every task parameter (default or override).
        substitution: How ``$name`` references were replaced (for locating errors).
        plugins_trusted: Whether the task's plugin, predicate and entry-point modules
            may be imported (were imported, for ``plugins:``); when False, stages of
            types no imported module registered are
            :class:`~taskc.spec.stages.unchecked.UncheckedStageSpec`.
    """

    spec: TaskSpec
    marks: SourceMap
    file: str
    root: str = ""
    parameters: Mapping[str, Any] = field(default_factory=dict)
    substitution: Substitution | None = field(default=None, compare=False, repr=False)
    plugins_trusted: bool = True

    @property
    def directory(self) -> str:
        """The directory relative paths in the task file are resolved against."""
        return os.path.dirname(self.file)

    def locate(self, path: YamlPath, *, key: bool = False) -> Mark:
        """Where the node at ``path`` (or, with ``key``, its key) is written."""
        return self.marks.locate(path, key=key)

    def diagnostic(
        self,
        path: YamlPath,
        message: str,
        *,
        severity: Severity = "error",
        key: bool = False,
    ) -> Diagnostic:
        """A diagnostic located at the node ``path`` of this task.

        Args:
            path: The YAML path of the offending node, e.g. ``stage.yaml_path + ("group",)``.
            message: What is wrong and how to fix it.
            severity: ``"error"`` or ``"warning"``.
            key: Point at the node's key rather than its value.

        Returns:
            The diagnostic, with the file, line and column of the node.
        """
        mark = self.locate(path, key=key)
        return Diagnostic(mark.file, mark.line, mark.column, format_path(path), message, severity)


Check = Callable[[LoadedTask], Iterable[Diagnostic]]
"""A semantic check of a schema-valid task."""

_CHECKS: list[Check] = []


def register_check(check: Check) -> Check:
    """Add a semantic check run by :func:`validate_file` after the schema (usable as a decorator).

    Args:
        check: Receives the loaded task, returns its diagnostics.

    Returns:
        The check itself.
    """
    if check not in _CHECKS:
        _CHECKS.append(check)
    return check


def registered_checks() -> list[Check]:
    """The semantic checks, in registration order."""
    return list(_CHECKS)


_entry_point_errors: list[str] | None = None


def load_entry_point_plugins() -> list[str]:
    """Import every module of the ``taskc.stages`` entry-point group, once per process.

    Only called when plugins are trusted (:func:`taskc.spec.trust.plugins_trusted`).

    Returns:
        One message per module that failed to import (the same list on later calls).
    """
    global _entry_point_errors
    if _entry_point_errors is None:
        _entry_point_errors = []
        for entry in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP):
            try:
                entry.load()
            except BaseException as exc:  # SystemExit too: a plugin must not decide the run
                _entry_point_errors.append(
                    f"cannot import the installed stage plugin '{entry.name}' "
                    f"({entry.value}, entry point group '{ENTRY_POINT_GROUP}'): "
                    f"{type(exc).__name__}: {exc}"
                )
    return _entry_point_errors


def _load_plugins(data: Any, marks: SourceMap) -> list[Diagnostic]:
    """Import the modules named under ``plugins:`` so they can register stage types."""
    if not isinstance(data, dict) or not isinstance(data.get("plugins"), list):
        return []
    found: list[Diagnostic] = []
    for i, name in enumerate(data["plugins"]):
        if not isinstance(name, str) or not _MODULE_PATH.fullmatch(name):
            continue  # the schema reports it
        try:
            importlib.import_module(name)
        except BaseException as exc:  # SystemExit too: a plugin must not decide the run
            mark = marks.locate(("plugins", i))
            found.append(
                Diagnostic(
                    mark.file,
                    mark.line,
                    mark.column,
                    format_path(("plugins", i)),
                    f"cannot import plugin '{name}': {type(exc).__name__}"
                    + (f": {exc}" if str(exc) else ""),
                )
            )
    return found


def check_schema(
    data: Any, marks: SourceMap, file: str
) -> tuple[TaskSpec | None, list[Diagnostic]]:
    """Validate loaded data against :class:`TaskSpec`.

    Args:
        data: The document's content.
        marks: Its source map.
        file: The task file.

    Returns:
        The spec (None if invalid) and the schema diagnostics.
    """
    if data is None:
        mark = marks.locate(())
        return None, [Diagnostic(file, mark.line, mark.column, "", "the task file is empty")]
    if isinstance(data, dict):
        # top-level "x-..." keys hold YAML anchors for reuse; they are not part of the task
        data = {k: v for k, v in data.items() if not (isinstance(k, str) and k.startswith("x-"))}
    try:
        spec = TaskSpec.model_validate(data)
    except ValidationError as error:
        return None, from_validation_error(error, marks, TaskSpec)
    except RecursionError:
        return None, [Diagnostic(file, 1, 1, "", "the task is nested too deeply")]
    return assign_paths(spec), []


Params = Mapping[str, Any]
"""Values of task parameters that replace their defaults, by name."""


def _has_error(diagnostics: Iterable[Diagnostic]) -> bool:
    return any(d.severity == "error" for d in diagnostics)


def _names_plugins(data: Any) -> bool:
    """Whether the raw task data lists modules under ``plugins:``."""
    plugins = data.get("plugins") if isinstance(data, dict) else None
    return isinstance(plugins, list) and bool(plugins)


def _load(
    path: str | os.PathLike[str],
    text: str | None,
    root: str | os.PathLike[str] | None,
    params: Params | None = None,
    origins: Mapping[str, str] | None = None,
    trusted: bool = False,
) -> tuple[LoadedTask | None, list[Diagnostic]]:
    document = load_yaml(path, text, root=root)
    diagnostics = list(document.diagnostics)
    if not document.ok:
        return None, sort_diagnostics(diagnostics)
    substitution = apply_parameters(document.data, document.marks, params, origins=origins)
    diagnostics += substitution.diagnostics
    if _has_error(diagnostics):
        return None, sort_diagnostics(diagnostics)
    if trusted:
        diagnostics += [
            Diagnostic(document.file, 1, 1, "", message) for message in load_entry_point_plugins()
        ]
        diagnostics += _load_plugins(substitution.data, document.marks)
    # untrusted: nothing is imported; a stage type a plugin may define is kept unchecked
    maybe_plugin = not trusted and (
        _names_plugins(substitution.data) or bool(declared_entry_points())
    )
    with unchecked_types(maybe_plugin):
        spec, found = check_schema(substitution.data, document.marks, document.file)
    diagnostics += [substitution.note(d) for d in found]
    if spec is None or _has_error(diagnostics):
        return None, sort_diagnostics(diagnostics)
    top = os.fspath(root) if root is not None else (os.path.dirname(document.file) or ".")
    loaded = LoadedTask(
        spec,
        document.marks,
        document.file,
        top,
        dict(substitution.values),
        substitution,
        plugins_trusted=trusted,
    )
    return loaded, sort_diagnostics(diagnostics)


def load_task(
    path: str | os.PathLike[str],
    text: str | None = None,
    *,
    root: str | os.PathLike[str] | None = None,
    params: Params | None = None,
    origins: Mapping[str, str] | None = None,
    trust_plugins: bool | None = None,
) -> LoadedTask:
    """Load a task file and validate it against the schema (no semantic checks).

    Args:
        path: The task file.
        text: Its content, when it is not read from disk.
        root: The directory includes must stay in (default: the task file's directory).
        params: Parameter values replacing the defaults of its ``parameters:``.
        origins: Where each of ``params`` comes from, for messages (e.g.
            ``"given by --param object_x"``).
        trust_plugins: Import the modules the task names (``plugins:``, ``predicate:``
            modules, installed ``taskc.stages`` entry points) and check what they
            define; None: only when ``TASKC_TRUST_PLUGINS=1``
            (:func:`taskc.spec.trust.plugins_trusted`).

    Returns:
        The loaded task.

    Raises:
        ConfigError: With every diagnostic found, if the file is not schema-valid.
    """
    trusted = plugins_trusted(trust_plugins)
    task, diagnostics = _load(path, text, root, params, origins, trusted)
    if task is None:
        raise ConfigError(diagnostics)
    return task


def validate_file(
    path: str | os.PathLike[str],
    text: str | None = None,
    *,
    checks: Sequence[Check] | None = None,
    root: str | os.PathLike[str] | None = None,
    params: Params | None = None,
    origins: Mapping[str, str] | None = None,
    trust_plugins: bool | None = None,
) -> list[Diagnostic]:
    """Every problem of a task file: YAML, parameters, schema, then the semantic checks.

    Semantic checks run only on a schema-valid file; all of them run, and all
    their diagnostics are returned together. A diagnostic about a value that
    came from a parameter names the parameter and where its value was given.

    Args:
        path: The task file.
        text: Its content, when it is not read from disk.
        checks: The semantic checks to run (default: the registered ones).
        root: The directory includes must stay in (default: the task file's directory).
        params: Parameter values replacing the defaults of its ``parameters:``.
        origins: Where each of ``params`` comes from, for messages.
        trust_plugins: Import the modules the task names (``plugins:``, ``predicate:``
            modules, installed ``taskc.stages`` entry points) and check what they
            define; None: only when ``TASKC_TRUST_PLUGINS=1``
            (:func:`taskc.spec.trust.plugins_trusted`).

    Returns:
        The diagnostics in file order; no error means the file is valid.
    """
    return load_and_validate(
        path,
        text,
        checks=checks,
        root=root,
        params=params,
        origins=origins,
        trust_plugins=trust_plugins,
    )[1]


def load_and_validate(
    path: str | os.PathLike[str],
    text: str | None = None,
    *,
    checks: Sequence[Check] | None = None,
    root: str | os.PathLike[str] | None = None,
    params: Params | None = None,
    origins: Mapping[str, str] | None = None,
    trust_plugins: bool | None = None,
) -> tuple[LoadedTask | None, list[Diagnostic]]:
    """Parse a task file once: the loaded task (if schema-valid) and every diagnostic.

    Args:
        path: The task file.
        text: Its content, when it is not read from disk.
        checks: The semantic checks to run (default: the registered ones).
        root: The directory includes must stay in (default: the task file's directory).
        params: Parameter values replacing the defaults of its ``parameters:``.
        origins: Where each of ``params`` comes from, for messages.
        trust_plugins: Import the modules the task names (``plugins:``, ``predicate:``
            modules, installed ``taskc.stages`` entry points) and check what they
            define; None: only when ``TASKC_TRUST_PLUGINS=1``
            (:func:`taskc.spec.trust.plugins_trusted`).

    Returns:
        The loaded task (None when the schema rejects it) and the diagnostics in
        file order; the task is valid when no diagnostic is an error.
    """
    trusted = plugins_trusted(trust_plugins)
    task, diagnostics = _load(path, text, root, params, origins, trusted)
    if task is None:
        return None, diagnostics
    note = task.substitution.note if task.substitution is not None else (lambda d: d)
    for check in registered_checks() if checks is None else checks:
        diagnostics.extend(note(d) for d in check(task))
    return task, sort_diagnostics(diagnostics)
