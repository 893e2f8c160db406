"""``taskc export FILE --format ros2|csv|npz --out PATH``: a solution for a robot's controller."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from taskc.cli.common import guarded
from taskc.export.exporter import ExportFormat, export_solution


@guarded
def export(
    file: Annotated[
        Path, typer.Argument(help="A solution file (taskc.solution/2).", show_default=False)
    ],
    format: Annotated[
        ExportFormat,
        typer.Option(
            "--format",
            "-f",
            help="ros2 (a folder), csv or npz (a file).",
            show_default=False,
            case_sensitive=False,
        ),
    ],
    out: Annotated[Path, typer.Option("--out", "-o", help="Where to write.", show_default=False)],
    solution: Annotated[
        int, typer.Option("--solution", "-s", help="Which solution (0 = the best).", min=0)
    ] = 0,
    rate: Annotated[
        float | None,
        typer.Option("--rate", help="CSV samples per second (default 100).", show_default=False),
    ] = None,
) -> None:
    """Write one solution as ROS 2 JointTrajectory YAML files, a resampled CSV or NumPy arrays.

    See docs/export.md for the files written and how to read them back.
    Exit code 0 when written, 1 for an invalid file or argument.
    """
    result = export_solution(file, format, out, solution=solution, rate=rate)
    for note in result.notes:
        typer.echo(note)
    for path in result.paths:
        typer.echo(f"wrote {path}")
