"""``taskc batch SWEEP --out DIR``: plan every variant of a sweep file."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated

import typer

EXIT_DONE = 0
EXIT_INVALID = 1
EXIT_SOME_ERRORS = 4
EXIT_INTERRUPTED = 130


def batch(
    sweep: Annotated[Path, typer.Argument(help="The sweep file (.yaml).", show_default=False)],
    out: Annotated[
        Path,
        typer.Option(
            "--out", "-o", help="Output directory; rerunning into it resumes.", show_default=False
        ),
    ],
    jobs: Annotated[
        int | None,
        typer.Option("--jobs", "-j", min=1, help="Worker processes (default: one per CPU)."),
    ] = None,
    max_solutions: Annotated[
        int | None,
        typer.Option(
            "--max-solutions",
            "-n",
            min=0,
            help="Solutions per variant (default: the sweep's, else the task's).",
        ),
    ] = None,
    timeout: Annotated[
        float | None,
        typer.Option(
            "--timeout",
            "-t",
            min=0.0,
            help="Planning seconds per variant (default: the sweep's, else the task's).",
        ),
    ] = None,
    record: Annotated[
        bool, typer.Option("--record", help="Also write each variant's plan.rrd.")
    ] = False,
    ray: Annotated[
        str | None,
        typer.Option(
            "--ray",
            help="Run on Ray: 'auto' starts a local instance, or a cluster "
            "address to join (needs pip install 'taskc[ray]').",
            show_default=False,
        ),
    ] = None,
    retry_errors: Annotated[
        bool, typer.Option("--retry-errors", help="Plan again the variants recorded as error.")
    ] = False,
) -> None:
    """Plan every variant of a sweep: DIR/<id>/solution.json and one row each in DIR/results.jsonl.

    The sweep and its task are checked first (nothing plans if they are invalid).
    Variants already complete in DIR are skipped, so the same command resumes an
    interrupted batch. A variant that raises, hangs past its timeout or loses its
    worker is retried once, then recorded as error. Ctrl-C finishes the running
    variants (twice: stops at once). Exit code 0 when every variant has a result
    and none is an error, 4 when some are errors, 1 for invalid input, 130 when
    interrupted.
    """
    from taskc.batch.runner import batch as run_batch
    from taskc.cli.batch_progress import BatchProgress, summary
    from taskc.cli.common import echo, report
    from taskc.errors import TaskcError

    progress = BatchProgress(sys.stderr, live=sys.stderr.isatty())
    try:
        result = run_batch(
            sweep,
            out,
            jobs=jobs,
            ray=ray,
            max_solutions=max_solutions,
            timeout=timeout,
            record=record,
            retry_errors=retry_errors,
            progress=progress,
        )
    except TaskcError as error:
        progress.clear()
        report(error)
        raise typer.Exit(EXIT_INVALID) from None
    progress.clear()
    echo(summary(result))
    if result.interrupted:
        echo("interrupted: rerun the same command to plan the rest", err=True)
        raise typer.Exit(EXIT_INTERRUPTED)
    if result.counts()["error"]:
        raise typer.Exit(EXIT_SOME_ERRORS)
