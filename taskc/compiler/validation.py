"""Full validation of task files: schema and spec checks, robot names, monitors, interfaces."""

from __future__ import annotations

import os
from collections.abc import Mapping

from taskc.errors import Diagnostic
from taskc.spec.validate import (
    Check,
    LoadedTask,
    Params,
    load_and_validate,
    registered_checks,
    validate_file,
)


def all_checks() -> list[Check]:
    """The spec layer's registered checks, then the robot, mesh, monitor and interface checks."""
    from taskc.compiler.checks import check_robot_names
    from taskc.compiler.interfaces import check_interfaces
    from taskc.compiler.mesh_files import check_mesh_files
    from taskc.compiler.monitors import check_monitors
    from taskc.compiler.user_properties import check_user_properties

    return [
        *registered_checks(),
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
) -> list[Diagnostic]:
    """Every problem of a task file, as ``taskc validate`` reports them, in file order.

    Args:
        path: The task file.
        text: Its content, when it is not read from disk.
        root: The directory includes must stay in (default: the task file's directory).
        params: Parameter values replacing the defaults of its ``parameters:``.
        origins: Where each of ``params`` comes from, for messages.

    Returns:
        The diagnostics; no error means the file is valid and compiles.
    """
    return validate_file(path, text, checks=all_checks(), root=root, params=params, origins=origins)


def load_validated(
    path: str | os.PathLike[str],
    text: str | None = None,
    *,
    root: str | os.PathLike[str] | None = None,
    params: Params | None = None,
    origins: Mapping[str, str] | None = None,
) -> tuple[LoadedTask | None, list[Diagnostic]]:
    """Parse and fully validate a task file once: the task (None if schema-invalid), diagnostics.

    Args:
        path: The task file.
        text: Its content, when it is not read from disk.
        root: The directory includes must stay in (default: the task file's directory).
        params: Parameter values replacing the defaults of its ``parameters:``.
        origins: Where each of ``params`` comes from, for messages.

    Returns:
        The loaded task and the diagnostics of :func:`validate_task_file`.
    """
    return load_and_validate(
        path, text, checks=all_checks(), root=root, params=params, origins=origins
    )
