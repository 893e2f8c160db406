"""Shared helpers of the CLI commands: error reporting and exit codes."""

from __future__ import annotations

import sys
from collections.abc import Callable
from functools import wraps
from pathlib import Path
from typing import Annotated, ParamSpec, TypeVar

import typer

from taskc.errors import ConfigError, TaskcError
from taskc.safetext import printable

RootOption = Annotated[
    Path | None,
    typer.Option(
        "--root",
        help="The directory includes must stay in (default: the task file's own directory).",
        exists=True,
        file_okay=False,
        show_default=False,
    ),
]
"""The ``--root DIR`` option of the commands that read task files."""

XacroArgs = Annotated[
    list[str] | None,
    typer.Option(
        "--xacro-arg",
        metavar="NAME=VALUE",
        help="A value for the robot's xacro:arg NAME (repeat for more).",
    ),
]
"""The ``--xacro-arg`` option of the commands that load robots."""

TrustOption = Annotated[
    bool | None,
    typer.Option(
        "--trust-plugins/--no-trust-plugins",
        help="Import the Python code the task files name (plugins:, predicate: modules, "
        "installed taskc.stages entry points) and check the stages it defines. Without "
        "it nothing is imported and those stages are reported as not checked; also set "
        "by TASKC_TRUST_PLUGINS=1. Only for files whose code you trust.",
        show_default=False,
    ),
]
"""The ``--trust-plugins`` option of ``validate`` and ``show`` (decided by ``taskc.spec.trust``)."""

P = ParamSpec("P")
R = TypeVar("R")


def echo(text: str = "", *, err: bool = False) -> None:
    """Print ``text`` (to stderr with ``err``), every control character in it escaped.

    Every line taskc prints goes through here: names, keys and values come from
    untrusted files, and an escape sequence or carriage return in them must not
    reach the terminal or a CI log. ``text`` may hold several lines.
    """
    safe = "\n".join(printable(line, one_line=False) for line in text.split("\n"))
    print(safe, file=sys.stderr if err else sys.stdout)


def report(error: TaskcError) -> None:
    """Print an error the way users read it: one line per diagnostic, on stderr."""
    if isinstance(error, ConfigError):
        for d in error.diagnostics:
            echo(str(d), err=True)
    else:
        echo(f"error: {error}", err=True)


def guarded(func: Callable[P, R]) -> Callable[P, R]:
    """Wrap a command so a ``TaskcError`` prints cleanly and exits with its code."""

    @wraps(func)
    def wrapper(*args: P.args, **kwargs: P.kwargs) -> R:
        try:
            return func(*args, **kwargs)
        except TaskcError as error:
            report(error)
            raise typer.Exit(error.exit_code) from None

    return wrapper


def xacro_arguments(values: list[str] | None) -> dict[str, str]:
    """``--xacro-arg NAME=VALUE`` options as a mapping.

    Raises:
        typer.BadParameter: A value without ``=`` or without a name.
    """
    out: dict[str, str] = {}
    for value in values or []:
        name, sep, rest = value.partition("=")
        if not sep or not name.strip():
            raise typer.BadParameter(
                f"'{value}' is not NAME=VALUE (e.g. --xacro-arg arm_id=fr3)",
                param_hint="--xacro-arg",
            )
        out[name.strip()] = rest
    return out


PARAM_HELP = (
    "Set a task parameter: NAME=VALUE, VALUE read as YAML (e.g. object_x=0.45 or "
    "'pose={xyz: [0.5, 0, 0.1]}'); repeatable."
)


def parse_params(assignments: list[str] | None) -> tuple[dict[str, object], dict[str, str]]:
    """The ``--param NAME=VALUE`` options as values and origins; a bad one exits 1.

    Returns:
        The values by name, and where each came from (``given by --param NAME``).
    """
    from taskc.spec.parameters import parse_assignment

    values: dict[str, object] = {}
    for text in assignments or []:
        try:
            name, value = parse_assignment(text)
        except ValueError as exc:
            echo(f"error: --param {exc}", err=True)
            raise typer.Exit(1) from None
        values[name] = value
    return values, {name: f"given by --param {name}" for name in values}
