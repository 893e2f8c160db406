"""``taskc check FILE``: replay a solution file against its robot and scene, independently."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from taskc.cli.common import XacroArgs, echo, xacro_arguments
from taskc.errors import Diagnostic


def _location(d: Diagnostic) -> str:
    where = f"{d.file}:{d.line}:{d.column}" if d.line else d.file
    path = f"{d.path}: " if d.path else ""
    return (
        f"{where}: {d.severity}: {path}{d.message}" if where else f"{d.severity}: {path}{d.message}"
    )


def check(
    file: Annotated[
        Path, typer.Argument(help="A solution file (taskc.solution/2).", show_default=False)
    ],
    solution: Annotated[
        int | None,
        typer.Option("--solution", "-s", help="Check only this solution (0 = the best).", min=0),
    ] = None,
    xacro_arg: XacroArgs = None,
    robot: Annotated[
        str | None,
        typer.Option(
            "--robot",
            help="Check against this robot (a bundled name or a config .yaml) instead of "
            "the one the file names.",
            metavar="NAME|CONFIG",
        ),
    ] = None,
    task: Annotated[
        Path | None,
        typer.Option(
            "--task",
            help="The task file the solutions claim to solve: each motion's recorded path "
            "constraints must be those the task gives its stage.",
            metavar="TASK.yaml",
        ),
    ] = None,
) -> None:
    """Replay solutions against the robot and scene they name: joins, limits, collisions.

    Prints a summary per solution followed by its findings. Exit code 0 when
    every checked solution is valid, 1 when one is not or the file is invalid.
    """
    from taskc.pipeline import TaskError
    from taskc.pipeline import check as check_solutions
    from taskc.robot.xacro import command_line_xacro_args

    try:
        with command_line_xacro_args(xacro_arguments(xacro_arg)):
            report = check_solutions(file, solution=solution, robot=robot, task=task)
    except TaskError as error:
        for d in error.diagnostics:
            echo(_location(d), err=True)
        echo(f"{file}: not checked: the file is invalid", err=True)
        raise typer.Exit(1) from None
    except Exception as error:  # a bug, not the file's fault: still no traceback for users
        echo(f"{file}: internal error while checking: {type(error).__name__}: {error}", err=True)
        raise typer.Exit(1) from None
    for line in report.lines():
        echo(line)
    if not report.valid:
        raise typer.Exit(1)
