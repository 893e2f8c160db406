"""Full validation of task files: schema and spec checks, robot names, monitors, interfaces."""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from typing import Any

from taskc.errors import Diagnostic
from taskc.spec.loader import load_yaml
from taskc.spec.parameters import apply_parameters
from taskc.spec.stages.wrappers import predicate_module
from taskc.spec.trust import declared_entry_points, plugins_trusted
from taskc.spec.validate import (
    Check,
    LoadedTask,
    Params,
    load_and_validate,
    registered_checks,
)


def all_checks() -> list[Check]:
    """The spec layer's registered checks, then the robot, mesh, monitor and interface checks."""
    from taskc.compiler.checks import check_robot_names
    from taskc.compiler.interfaces import check_interfaces
    from taskc.compiler.mesh_files import check_mesh_files
    from taskc.compiler.monitors import check_monitors
    from taskc.compiler.plugin_code import check_plugin_code
    from taskc.compiler.user_properties import check_user_properties

    return [
        *registered_checks(),
        check_plugin_code,
        check_user_properties,
        check_robot_names,
        check_mesh_files,
        check_monitors,
        check_interfaces,
    ]


def validate_task_file(
    path: str | os.PathLike[str],
    text: str | None = None,
    *,
    root: str | os.PathLike[str] | None = None,
    params: Params | None = None,
    origins: Mapping[str, str] | None = None,
    trust_plugins: bool | None = None,
) -> list[Diagnostic]:
    """Every problem of a task file, as ``taskc validate`` reports them, in file order.

    Args:
        path: The task file.
        text: Its content, when it is not read from disk.
        root: The directory includes must stay in (default: the task file's directory).
        params: Parameter values replacing the defaults of its ``parameters:``.
        origins: Where each of ``params`` comes from, for messages.
        trust_plugins: Import the code the task names and check what it defines
            (default: only with ``TASKC_TRUST_PLUGINS=1``, see :mod:`taskc.spec.trust`).

    Returns:
        The diagnostics; no error means the file is valid and compiles.
    """
    return load_validated(
        path, text, root=root, params=params, origins=origins, trust_plugins=trust_plugins
    )[1]


def load_validated(
    path: str | os.PathLike[str],
    text: str | None = None,
    *,
    root: str | os.PathLike[str] | None = None,
    params: Params | None = None,
    origins: Mapping[str, str] | None = None,
    trust_plugins: bool | None = None,
) -> tuple[LoadedTask | None, list[Diagnostic]]:
    """Parse and fully validate a task file once: the task (None if schema-invalid), diagnostics.

    Args:
        path: The task file.
        text: Its content, when it is not read from disk.
        root: The directory includes must stay in (default: the task file's directory).
        params: Parameter values replacing the defaults of its ``parameters:``.
        origins: Where each of ``params`` comes from, for messages.
        trust_plugins: Import the code the task names and check what it defines
            (default: only with ``TASKC_TRUST_PLUGINS=1``, see :mod:`taskc.spec.trust`).

    Returns:
        The loaded task and the diagnostics of :func:`validate_task_file`.
    """
    return load_and_validate(
        path,
        text,
        checks=all_checks(),
        root=root,
        params=params,
        origins=origins,
        trust_plugins=trust_plugins,
    )


def names_code(
    path: str | os.PathLike[str],
    *,
    root: str | os.PathLike[str] | None = None,
    params: Params | None = None,
) -> bool:
    """Whether validating a file with trust would import code: plugins, predicates, entry points.

    Reads the file (and its includes) only; imports nothing.
    """
    if declared_entry_points():
        return True
    document = load_yaml(path, root=root)
    if not document.ok:
        return False
    data = apply_parameters(document.data, document.marks, params).data
    return _has_code(data)


def _has_code(data: Any) -> bool:
    if isinstance(data, dict):
        if data.get("plugins"):
            return True
        predicate = data.get("predicate")
        if isinstance(predicate, str) and predicate_module(predicate):
            return True
        return any(_has_code(value) for value in data.values())
    if isinstance(data, list):
        return any(_has_code(value) for value in data)
    return False


def validate_task_files(
    files: Sequence[str | os.PathLike[str]],
    *,
    root: str | os.PathLike[str] | None = None,
    params: Params | None = None,
    origins: Mapping[str, str] | None = None,
    trust_plugins: bool | None = None,
) -> list[Diagnostic]:
    """Every problem of several task files, each judged on its own (``taskc validate``).

    With trust (:func:`taskc.spec.trust.plugins_trusted`), a file that names code is
    validated in a fresh process (:mod:`taskc.compiler.isolated`), so what one
    file's plugins do cannot change another file's verdict; without trust nothing
    is imported and every file is validated here.

    Args:
        files: The task files.
        root: The directory includes must stay in (default: each file's directory).
        params: Parameter values replacing the defaults of their ``parameters:``.
        origins: Where each of ``params`` comes from, for messages.
        trust_plugins: Import and check the code the files name (default: only with
            ``TASKC_TRUST_PLUGINS=1``).

    Returns:
        The diagnostics of every file, file after file.
    """
    from taskc.compiler.isolated import validate_in_child
    from taskc.robot.xacro import given_xacro_args

    trusted = plugins_trusted(trust_plugins)
    out: list[Diagnostic] = []
    for file in files:
        if trusted and names_code(file, root=root, params=params):
            out += validate_in_child(
                os.fspath(file),
                root=None if root is None else os.fspath(root),
                params=params,
                origins=origins,
                xacro_args=given_xacro_args(),
            )
        else:
            out += validate_task_file(
                file, root=root, params=params, origins=origins, trust_plugins=trusted
            )
    return out
