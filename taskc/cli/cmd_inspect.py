"""``taskc inspect FILE [STAGE]``: stages, solutions and failed attempts, without a viewer."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from taskc.cli.common import echo
from taskc.errors import ConfigError


def inspect(
    file: Annotated[
        Path,
        typer.Argument(help="A recording (plan.rrd) or a solution file.", show_default=False),
    ],
    stage: Annotated[
        str | None,
        typer.Argument(
            help="A stage path (e.g. 'pick object/grasp pose IK') or a unique stage name.",
            show_default=False,
        ),
    ] = None,
) -> None:
    """Show the stage tree with ✓ solutions, ✗ failures and time, or one stage's attempts.

    Without STAGE: the tree and the first stage that failed without any
    solution, with its comments. With STAGE: each of its solutions and failed
    attempts with cost and comment (from a recording; a solution file holds
    only the full solutions). Exit code 1 for a missing or invalid file or an
    unknown stage.
    """
    from taskc.record.inspect_report import inspect_file

    try:
        lines = inspect_file(file, stage)
    except ConfigError as error:
        for d in error.diagnostics:
            where = f"{d.file}:{d.line}:{d.column}" if d.line else d.file
            path = f"{d.path}: " if d.path else ""
            echo(f"{where}: error: {path}{d.message}", err=True)
        raise typer.Exit(1) from None
    for line in lines:
        echo(line)
