"""``taskc validate FILE...``: check task files before any planning."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from typing import Annotated

import typer

from taskc.cli.common import (
    PARAM_HELP,
    RootOption,
    TrustOption,
    XacroArgs,
    echo,
    parse_params,
    xacro_arguments,
)


def validate(
    files: Annotated[list[Path], typer.Argument(help="Task files to check.", show_default=False)],
    as_json: Annotated[
        bool,
        typer.Option(
            "--json", help="Print a JSON list of {file, line, column, path, message, severity}."
        ),
    ] = False,
    xacro_arg: XacroArgs = None,
    root: RootOption = None,
    param: Annotated[
        list[str] | None, typer.Option("--param", "-p", help=PARAM_HELP, show_default=False)
    ] = None,
    strict: Annotated[
        bool,
        typer.Option("--strict", help="Treat warnings as errors (exit 1 on any warning), for CI."),
    ] = False,
    trust_plugins: TrustOption = None,
) -> None:
    """Check task files: YAML, schema, robot and scene names, references, interface directions.

    Every error of every file is reported at once; nothing is planned and no code
    the files name is imported (see --trust-plugins). Exit code 0 when every file
    is valid, 1 otherwise (with --strict, also on a warning).
    """
    from taskc.compiler.validation import validate_task_files
    from taskc.robot.xacro import command_line_xacro_args

    params, origins = parse_params(param)
    with command_line_xacro_args(xacro_arguments(xacro_arg)):
        diagnostics = validate_task_files(
            files, root=root, params=params, origins=origins, trust_plugins=trust_plugins
        )
    if strict:
        diagnostics = [replace(d, severity="error") for d in diagnostics]
    errors = [d for d in diagnostics if d.severity == "error"]
    if as_json:
        echo(json.dumps([d.to_dict() for d in diagnostics], indent=2))
    else:
        for d in diagnostics:
            echo(str(d))
        bad = len({d.file for d in errors})
        if errors:
            noun = "error" if len(errors) == 1 else "errors"
            echo(f"{len(errors)} {noun} in {bad} of {len(files)} file(s)", err=True)
        else:
            warnings = len(diagnostics)
            note = f" ({warnings} warning{'s' if warnings != 1 else ''})" if warnings else ""
            echo(f"{len(files)} file(s) valid{note}", err=True)
    if errors:
        raise typer.Exit(1)
